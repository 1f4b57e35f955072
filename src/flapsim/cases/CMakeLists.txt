# Scenario kinds (validation cases and simulations) that `flapsim run` and `flapsim validate`
# know. Each file registers its kinds with FLAPSIM_REGISTER_KIND (scenario/kind.hpp); they are
# compiled into the executable as an object library so that the registrations are kept.
file(GLOB case_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT case_sources)
  return()
endif()
add_library(flapsim_cases OBJECT ${case_sources})
get_property(flapsim_libs GLOBAL PROPERTY FLAPSIM_LIBS)
target_link_libraries(flapsim_cases PUBLIC ${flapsim_libs})
