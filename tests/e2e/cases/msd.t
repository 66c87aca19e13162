CONTINUOUS SYSTEM msd        " m x'' + c x' + k x = F
INPUT F
OUTPUT x
STATE x v
DER dx dv
dx = v
dv = (F - c*v - k*x)/m
F: 0
m: 1
c: 2
k: 5
END
