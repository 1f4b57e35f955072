# Validation cases of the FFT Poisson solver (src/flapsim/cases/vpm_poisson_cases.cpp):
# convergence studies at N = 32, 64, 128 on closed-form fields.
flapsim_validation(poisson-blob TIMEOUT 600)
flapsim_validation(poisson-column TIMEOUT 600)
