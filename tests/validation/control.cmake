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
# The free-flight kinds (cases/flight.hpp): the full cases at h = 5 cm are long; make test
# flies each on the coarse grid for a few periods and checks the mechanics
# (tests/validation/check_flight.py): hold, release, loops, outputs, with the kinds' default
# freed coordinates (the trim: X, Z and pitch, and X and Z alone too; the speed step and the
# power table: X and Z).
flapsim_validation(ibis-trim LONG TIMEOUT 14400)
flapsim_validation(ibis-speed-step LONG TIMEOUT 28800)
flapsim_validation(power-table LONG TIMEOUT 28800)
set(_check "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_flight.py")
set(_flight "--set control.hold_periods=2 --set wake.periods=1 --set output.field_phases=2")
add_test(NAME control.ibis-trim.coarse
  COMMAND sh -c "$<TARGET_FILE:flapsim> run scenarios/ibis_trim.toml ${_coarse} ${_flight} \
    --set trim.free_periods=3 \
    --out ${CMAKE_CURRENT_BINARY_DIR}/trim_coarse > /dev/null \
    && ${_check} ${CMAKE_CURRENT_BINARY_DIR}/trim_coarse ibis-trim 2 3 x-z-pitch"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME control.ibis-trim.coarse.x-z
  COMMAND sh -c "$<TARGET_FILE:flapsim> run scenarios/ibis_trim.toml ${_coarse} ${_flight} \
    --set trim.free_periods=2 --set control.free=x-z \
    --out ${CMAKE_CURRENT_BINARY_DIR}/trim_coarse_xz > /dev/null \
    && ${_check} ${CMAKE_CURRENT_BINARY_DIR}/trim_coarse_xz ibis-trim 2 2 x-z"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME control.ibis-speed-step.coarse
  COMMAND sh -c "$<TARGET_FILE:flapsim> run scenarios/ibis_speed_step.toml ${_coarse} ${_flight} \
    --set speed.t_step=0.6 --set speed.ramp=0.25 --set speed.t_end=1.0 \
    --out ${CMAKE_CURRENT_BINARY_DIR}/speed_step_coarse > /dev/null \
    && ${_check} ${CMAKE_CURRENT_BINARY_DIR}/speed_step_coarse ibis-speed-step 2 2 x-z -1"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME control.power-table.coarse
  COMMAND sh -c "$<TARGET_FILE:flapsim> run scenarios/power_table.toml ${_coarse} ${_flight} \
    --set power.free_periods=2 --set power.check_periods=1 --set power.speeds=[14,16] \
    --set power.stall=separation-lag \
    --out ${CMAKE_CURRENT_BINARY_DIR}/power_coarse > /dev/null \
    && ${_check} ${CMAKE_CURRENT_BINARY_DIR}/power_coarse power-table 2 2 x-z"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(control.ibis-trim.coarse control.ibis-trim.coarse.x-z
  control.ibis-speed-step.coarse
  control.power-table.coarse PROPERTIES LABELS "validation" TIMEOUT 900)
