" Thesis Fig. 3.11: tau = (0.1, 5.88, 0.98) Nm: tau2 and tau3 balance gravity,
" so the arm moves as in the case G = 0, tau = (0.1, 0, 0).
" Writes out/thesis/fig3_11.csv (t, theta1..3, thetadot1..3 every 0.01 s) and
" out/thesis/fig3_11.svg (theta1..3 against time, as captioned in the thesis).
MACRO fig3_11
thesis_arm 0.5
par torque1: 0.1
par torque2: 5.88
par torque3: 0.98
simu 0 10 0.01
export out/thesis/fig3_11.csv
split 1 1
mark
plot theta1 theta2 theta3
axes h 't [s]' v 'theta [rad]'
legend
text 'Fig. 3.11 The angular positions, G = 9.8, tau1 = 0.1 Nm, tau2 = 5.88 Nm, tau3 = 0.98 Nm'
hcopy out/thesis/fig3_11.svg
END
