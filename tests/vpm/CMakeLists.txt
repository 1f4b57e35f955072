# One test executable per file, so that each part builds on its own:
# poisson*_test.cpp / green*_test.cpp link flapsim::vpm_poisson, the others flapsim::vpm.
# The tests that run a validation driver or start from a closed-form flow of
# src/flapsim/validation/ also link flapsim::validation.
file(GLOB vpm_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(validation_tests diffusion_test high_re_ring_test outflow_test poisson_fields_test
    poisson_test reproject_test shift_test solver_test vortex_ring_test)
foreach(src IN LISTS vpm_tests)
  get_filename_component(stem ${src} NAME_WE)
  if(stem MATCHES "^(poisson|green|grid|field)")
    set(libs flapsim::vpm_poisson)
  else()
    set(libs flapsim::vpm)
  endif()
  if(stem IN_LIST validation_tests)
    if(NOT TARGET flapsim::validation)
      continue()
    endif()
    list(APPEND libs flapsim::validation)
  endif()
  # The Re = 2e5 ring runs many turnover times: a long study, not a unit test.
  set(labels unit)
  if(stem MATCHES "^high_re_ring")
    set(labels long)
  endif()
  list(GET libs 0 lib)
  if(TARGET ${lib})
    flapsim_test(vpm_${stem} SOURCES ${src} LIBS ${libs} LABELS ${labels} TIMEOUT 1800)
  endif()
endforeach()
