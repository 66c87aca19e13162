" Thesis Fig. 3.13: tau = (0.1, 2, 0.1) Nm.
" Writes out/thesis/fig3_13.csv (t, theta1..3, thetadot1..3 every 0.01 s) and
" out/thesis/fig3_13.svg (theta1..3 against time, as captioned in the thesis).
MACRO fig3_13
thesis_arm 0.5
par torque1: 0.1
par torque2: 2
par torque3: 0.1
simu 0 10 0.01
export out/thesis/fig3_13.csv
split 1 1
mark
plot theta1 theta2 theta3
axes h 't [s]' v 'theta [rad]'
legend
text 'Fig. 3.13 The angular positions, G = 9.8, tau1 = 0.1 Nm, tau2 = 2 Nm, tau3 = 0.1 Nm'
hcopy out/thesis/fig3_13.svg
END
