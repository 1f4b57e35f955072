# Validation cases of the bird's body (src/flapsim/cases/bird_cases.cpp).
flapsim_validation(multibody-momentum)
flapsim_validation(feathers-spread)
