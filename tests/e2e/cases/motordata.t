CONTINUOUS SYSTEM motordata  " thesis eq. 6-1 driven so that y follows two tones
" a0 y'' + a1 y' + a2 y = u - f1 sign(w + |w|) - f2 sign(w - |w|), the
" angle y and speed w in closed form (no sticking: w crosses 0 with an
" acceleration), u computed from them. For ident's tests and examples.
TIME t
OUTPUT u y w
y = 2*(1 - cos(w1*t)) + 0.6*(1 - cos(w2*t))
w = 2*w1*sin(w1*t) + 0.6*w2*sin(w2*t)
acc = 2*w1*w1*cos(w1*t) + 0.6*w2*w2*cos(w2*t)
fric = IF w > 0 THEN f1 ELSE IF w < 0 THEN -f2 ELSE 0
u = a0*acc + a1*w + a2*y + fric
w1: 3.14159265358979    " 0.5 Hz
w2: 10.6814150222053    " 1.7 Hz
a0: 0.8
a1: 3
a2: 0.5
f1: 26
f2: 10
END
