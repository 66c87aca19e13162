CONTINUOUS SYSTEM sqrt_start   " not differentiable where it starts
STATE x
DER dx
dx = -sqrt(x)
END
