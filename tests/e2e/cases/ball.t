CONTINUOUS SYSTEM ball    " a ball bouncing on the floor h = 0
STATE h v
DER dh dv
dh = v
dv = -g
energy = g*h + v^2/2
WHEN h < 0 AND v < 0 THEN v = -e*v
g: 9.81
e: 0.8
h: 1
END
