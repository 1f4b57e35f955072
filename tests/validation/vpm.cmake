# Validation cases of src/flapsim/vpm. The vortex ring and the high-Re ring repeat
# the GoogleTests of tests/vpm through the CLI; they are the longest and are labelled long.
flapsim_validation(reprojection TIMEOUT 300)
flapsim_validation(diffusion TIMEOUT 600)
flapsim_validation(outflow TIMEOUT 900)
flapsim_validation(vortex-ring LONG TIMEOUT 1800)
flapsim_validation(high-re-ring LONG TIMEOUT 1800)
