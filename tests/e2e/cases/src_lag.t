CONTINUOUS SYSTEM src_lag   " x' = (u - x)/tau, driven by a source
INPUT u
OUTPUT x
STATE x
DER dx
dx = (u - x)/tau
tau: 0.2
END
