" The unit hub torque of thesis Figs. 4.19-4.20 on two models at once (the
" Ritz block `ritz` and the exact model's modal realisation `exact`), and a
" discrete system keeping the largest difference of their tip angles.
CONNECTING SYSTEM ritz_push
tau[ritz] = 1
tau[exact] = 1
a[ritzcheck] = thetatip[ritz]
b[ritzcheck] = thetatip[exact]
END

DISCRETE SYSTEM ritzcheck
INPUT a b
STATE worst
NEW nworst
OUTPUT worst
TIME t
TSAMP ts
nworst = max(worst, abs(a - b))
ts = t + 0.0001
END
