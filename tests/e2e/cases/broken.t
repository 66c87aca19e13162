" The derivative becomes infinite at t = 1 (a division by zero).
CONTINUOUS SYSTEM broken
STATE x
DER dx
TIME t
dx = IF t < 1 THEN 1 ELSE 1/d
d: 0
END
