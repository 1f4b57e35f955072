# Lifting-line work per step (sampling excluded: that is the flow solver's) against one VPM step
# at the same resolution (target < 5 %). docs/PERFORMANCE.md, "Lifting line".
if(TARGET flapsim::vpm)
  flapsim_bench(liftingline_bench SOURCES liftingline_bench.cpp LIBS flapsim::liftingline flapsim::vpm)
endif()
