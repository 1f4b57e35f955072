# Validation cases run through the CLI (`flapsim validate CASE --json`), one ctest each.
# Each module lists its cases in tests/validation/<module>.cmake with flapsim_validation(...).
file(GLOB validation_cmakes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f IN LISTS validation_cmakes)
  include(${f})
endforeach()
