" x' = x^2 from x = 1: x = 1/(1 - t) leaves every number before t = 1.
CONTINUOUS SYSTEM blowup
STATE x
DER dx
OUTPUT x
dx = x*x
x: 1
END
