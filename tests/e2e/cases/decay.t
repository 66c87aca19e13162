" First-order decay x' = -k x, for the end-to-end cases.
CONTINUOUS SYSTEM decay
STATE x
DER dx
OUTPUT x
dx = -k*x
k: 2
x: 1
END
