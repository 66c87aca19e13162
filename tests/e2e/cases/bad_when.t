CONTINUOUS SYSTEM parse
STATE h v
DER dh dv
dh = v
dv = -9.81
WHEN h < 0 v = 1
WHEN h < 0 THEN
WHEN h < 0 THEN v -0.8*v
WHEN THEN v = 1
WHEN h < 0 THEN v = -v,
END
WHEN h < 0 THEN v = 0

CONTINUOUS SYSTEM check
INPUT u
STATE h v
DER dh dv
TIME t
dh = v
dv = -9.81
y = 2*h
WHEN h < 0 THEN y = 0, dv = 1, u = 0, t = 1, g = 9.81
WHEN h == 0 THEN v = -v, v = 0
WHEN sin(h) THEN h = 0
WHEN h < 0 AND k THEN h[other] = 1
k: 1
END

DISCRETE SYSTEM samp
STATE x
NEW nx
TSAMP ts
TIME t
nx = x
ts = t + 1
WHEN x > 1 THEN x = 0
END

CONTINUOUS SYSTEM never
STATE x
DER dx
dx = 1
WHEN k > 1 THEN x = 0
k: 2
INITIAL
WHEN x > 1 THEN x = 0
SORT
END
