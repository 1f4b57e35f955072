# Validation case of src/flapsim/coupling: the ibis with its body held fixed, five
# periods at h and at h/1.5 (tens of minutes on 2 cores): long, run by hand.
flapsim_validation(ibis-fixed LONG TIMEOUT 7200)
