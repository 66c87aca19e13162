CONTINUOUS SYSTEM kinks   " one switch of each kind, named as written
STATE a b c
DER da db dc
TIME t
da = IF t >= 0.5 AND a < 10 THEN 1 ELSE 0
db = abs(t - 0.75)
dc = floor(2*t) + max(t, 1.25)
END
