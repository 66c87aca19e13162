" The arm block beside the parsed listings (threelink_native.t): the
" listing's torques drive the block, and a discrete system keeps the largest
" difference between their joint angles up to the time `until`.
CONNECTING SYSTEM arm_torques
tau1[arm] = torque1[ThreeLinkSys]
tau2[arm] = torque2[ThreeLinkSys]
tau3[arm] = torque3[ThreeLinkSys]
END

DISCRETE SYSTEM armcheck
INPUT a1 a2 a3 b1 b2 b3
STATE worst
NEW nworst
OUTPUT worst
TIME t
TSAMP ts
gap = max(abs(a1 - b1), abs(a2 - b2), abs(a3 - b3))
nworst = IF t <= until THEN max(worst, gap) ELSE worst
ts = t + 0.01
until: 10
END

CONNECTING SYSTEM arm_compare
a1[armcheck] = theta1[ThreeLinkSys]
a2[armcheck] = theta2[ThreeLinkSys]
a3[armcheck] = theta3[ThreeLinkSys]
b1[armcheck] = q1[arm]
b2[armcheck] = q2[arm]
b3[armcheck] = q3[arm]
END
