" Thesis Fig. 3.12: as Fig. 3.11 with a larger elbow torque tau3 = 1 Nm.
" Writes out/thesis/fig3_12.csv (t, theta1..3, thetadot1..3 every 0.01 s) and
" out/thesis/fig3_12.svg (theta1..3 against time).
MACRO fig3_12
thesis_arm 0.5
par torque1: 0.1
par torque2: 5.88
par torque3: 1
simu 0 10 0.01
export out/thesis/fig3_12.csv
plot theta1 theta2 theta3
text 'Fig. 3.12: tau = (0.1, 5.88, 1)'
hcopy out/thesis/fig3_12.svg
END
