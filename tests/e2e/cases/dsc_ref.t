DISCRETE SYSTEM dsc_ref     " eq. 6-8 in the system language, to check the dsc1 block
INPUT w y
OUTPUT u
STATE s ep yp wp
NEW ns nep nyp nwp
TIME t
TSAMP ts
e = w - y
ns = s + e
v = kp*e + ki*ns + kd*(e - ep) - kv*(y - yp) + kf*(w - wp)
u = IF v < umin THEN umin ELSE IF v > umax THEN umax ELSE v
nep = e
nyp = y
nwp = w
ts = t + h
kp: 100
ki: 0
kd: 0
kv: 0
kf: 0
h: 0.00390625
umin: -125
umax: 150
END
