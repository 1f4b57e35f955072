# Validation cases of src/flapsim/liftingline (issue 5). The default cases use the prescribed
# wake (fast, in `make test`); the *-vpm cases immerse the line in the VPM flow and are long
# (docs/validation/liftingline.md: measured run times on the shared 2-core machine).
flapsim_validation(elliptic-wing TIMEOUT 600)
flapsim_validation(ll-remap TIMEOUT 300)
flapsim_validation(impulsive-start TIMEOUT 300)
flapsim_validation(elliptic-wing-vpm LONG TIMEOUT 7200)
flapsim_validation(ll-remap-vpm LONG TIMEOUT 3600)
flapsim_validation(impulsive-start-vpm LONG TIMEOUT 3600)
