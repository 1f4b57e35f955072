# Validation cases of src/flapsim/polar (issue 5).
flapsim_validation(polar TIMEOUT 120)
