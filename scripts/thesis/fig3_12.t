" Thesis Fig. 3.12: as Fig. 3.11 with a larger elbow torque tau3 = 1 Nm.
" Writes out/thesis/fig3_12.csv (t, theta1..3, thetadot1..3 every 0.01 s) and
" out/thesis/fig3_12.svg (theta1..3 against time, as captioned in the thesis).
MACRO fig3_12
thesis_arm 0.5
par torque1: 0.1
par torque2: 5.88
par torque3: 1
simu 0 10 0.01
export out/thesis/fig3_12.csv
split 1 1
mark
plot theta1 theta2 theta3
axes h 't [s]' v 'theta [rad]'
legend
text 'Fig. 3.12 The angular positions, G = 9.8, tau1 = 0.1 Nm, tau2 = 5.88 Nm, tau3 = 1 Nm'
" Chaotic: independent accurate solutions part after 2.7 s (docs/reproduction.md).
mark h 2.7 'not reproducible after 2.7 s'
hcopy out/thesis/fig3_12.svg
END
