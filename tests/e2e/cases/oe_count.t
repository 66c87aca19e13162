" A DISCRETE system that counts its samples: loaded beside a continuous
" model, it makes ident oe fall back to differences of simulations.
DISCRETE SYSTEM oe_count
STATE n
NEW nn
TIME t
TSAMP ts
nn = n + 1
ts = t + 0.5
END
