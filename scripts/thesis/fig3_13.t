" Thesis Fig. 3.13: tau = (0.1, 2, 0.1) Nm.
" Writes out/thesis/fig3_13.csv (t, theta1..3, thetadot1..3 every 0.01 s).
MACRO fig3_13
thesis_arm 0.5
par torque1: 0.1
par torque2: 2
par torque3: 0.1
simu 0 10 0.01
export out/thesis/fig3_13.csv
END
