# The fuzzing harnesses' bodies (fuzz/fuzz_entries.hpp) over the seed corpora (the shipped
# scenarios and polars) and every input a fuzzing run found and we fixed (regressions/<reader>/).
if(TARGET flapsim_fuzz_entries)
  flapsim_test(fuzz_regression_test SOURCES fuzz_regression_test.cpp LIBS flapsim_fuzz_entries
    flapsim_cases)
endif()
