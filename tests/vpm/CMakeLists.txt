# One test executable per file, so that each part builds on its own:
# poisson*_test.cpp / green*_test.cpp link flapsim::vpm_poisson, the others flapsim::vpm.
file(GLOB vpm_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src IN LISTS vpm_tests)
  get_filename_component(stem ${src} NAME_WE)
  if(stem MATCHES "^(poisson|green|grid|field)")
    set(lib flapsim::vpm_poisson)
  else()
    set(lib flapsim::vpm)
  endif()
  # The Re = 2e5 ring runs many turnover times: a long study, not a unit test.
  set(labels unit)
  if(stem MATCHES "^high_re_ring")
    set(labels long)
  endif()
  if(TARGET ${lib})
    flapsim_test(vpm_${stem} SOURCES ${src} LIBS ${lib} LABELS ${labels} TIMEOUT 1800)
  endif()
endforeach()
