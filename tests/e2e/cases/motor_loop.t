DISCRETE SYSTEM pctl       " a P controller sampled at 256 Hz (thesis 6.2.3)
INPUT y
OUTPUT u
STATE k
NEW nk
TIME t
TSAMP ts
u = kp*(yr - y)
nk = k + 1
ts = t + h
kp: 100
yr: 1
h: 0.00390625
END

CONNECTING SYSTEM loop
y[pctl] = y[m]
u[m] = u[pctl]
END
