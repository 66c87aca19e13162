" Thesis Fig. 3.13: tau = (0.1, 2, 0.1) Nm.
" Writes out/thesis/fig3_13.csv (t, theta1..3, thetadot1..3 every 0.01 s) and
" out/thesis/fig3_13.svg (theta1..3 against time).
MACRO fig3_13
thesis_arm 0.5
par torque1: 0.1
par torque2: 2
par torque3: 0.1
simu 0 10 0.01
export out/thesis/fig3_13.csv
plot theta1 theta2 theta3
text 'Fig. 3.13: tau = (0.1, 2, 0.1)'
hcopy out/thesis/fig3_13.svg
END
