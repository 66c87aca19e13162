CONTINUOUS SYSTEM plant      " (s + 2) / ((s + 1)(s + 3)(s + 4))
INPUT u
OUTPUT y
STATE x1 x2 x3
DER dx1 dx2 dx3
dx1 = x2
dx2 = x3
dx3 = u - 12*x1 - 19*x2 - 8*x3
y = 2*x1 + x2
u: 0
END
