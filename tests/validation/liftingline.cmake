# Validation cases of src/flapsim/liftingline (issue 5). Prescribed-wake defaults; the VPM-wake
# runs are by hand (--set wake.model=vpm, docs/validation/liftingline.md).
flapsim_validation(elliptic-wing TIMEOUT 600)
flapsim_validation(ll-remap TIMEOUT 300)
flapsim_validation(impulsive-start TIMEOUT 300)
