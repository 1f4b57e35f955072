# Validation cases of src/flapsim/polar.
flapsim_validation(polar TIMEOUT 120)
