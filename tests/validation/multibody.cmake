# Validation cases of the multibody engine (src/flapsim/cases/multibody_cases.cpp).
flapsim_validation(multibody-energy)
flapsim_validation(multibody-inverse)
flapsim_validation(multibody-analytic)
