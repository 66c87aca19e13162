" Thesis Fig. 3.10: no gravity, a waist torque tau1 = 0.1 Nm, the shoulder
" starting at theta2(0) = -1: the links fly like sticks without weight.
" Writes out/thesis/fig3_10.csv (t, theta1..3, thetadot1..3 every 0.01 s) and
" out/thesis/fig3_10.svg (theta1..3 against time, as captioned in the thesis).
MACRO fig3_10
thesis_arm 0.5
par G: 0
par torque1: 0.1
init theta2: -1
simu 0 10 0.01
export out/thesis/fig3_10.csv
split 1 1
mark
plot theta1 theta2 theta3
axes h 't [s]' v 'theta [rad]'
legend
text 'Fig. 3.10 The angular positions, G = 0, tau1 = 0.1 Nm, theta2(0) = -1'
hcopy out/thesis/fig3_10.svg
END
