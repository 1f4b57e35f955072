# Validation cases of the fixed-body control kinds (src/flapsim/cases/control_cases.cpp,
# equilibrium_cases.cpp). The full cases (h = 5 cm: 9 runs of 4 periods; one run of ~60
# periods) are long; make test runs each on a coarse grid (h = 10 cm, wider domain so that
# the wing tips stay 3 h inside it) for its mechanics: the runs complete and write their results.
flapsim_validation(ibis-identify LONG TIMEOUT 14400)
flapsim_validation(ibis-equilibrium LONG TIMEOUT 14400)
set(_coarse "--set resolution.h=0.1 --set resolution.line_points=9 --set domain.half_width=1.1 \
--set domain.half_height=1.0 --no-plots -q")
add_test(NAME control.ibis-identify.coarse
  COMMAND sh -c "$<TARGET_FILE:flapsim> run scenarios/ibis_identify.toml ${_coarse} \
    --set identify.period=2 --out ${CMAKE_CURRENT_BINARY_DIR}/identify_coarse > /dev/null \
    && test -s ${CMAKE_CURRENT_BINARY_DIR}/identify_coarse/S.json \
    && test -s ${CMAKE_CURRENT_BINARY_DIR}/identify_coarse/S.csv"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME control.ibis-equilibrium.coarse
  COMMAND sh -c "$<TARGET_FILE:flapsim> run scenarios/ibis_equilibrium.toml ${_coarse} \
    --set equilibrium.A_sY=[4,5] --set equilibrium.warmup_periods=1 \
    --set equilibrium.max_corrections=2 --out ${CMAKE_CURRENT_BINARY_DIR}/equilibrium_coarse \
    > /dev/null && test -s ${CMAKE_CURRENT_BINARY_DIR}/equilibrium_coarse/equilibrium.json"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(control.ibis-identify.coarse control.ibis-equilibrium.coarse
  PROPERTIES LABELS "validation" TIMEOUT 900)
