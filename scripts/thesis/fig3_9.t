" Thesis Fig. 3.9: as Fig. 3.8 without gravity (G = 0): the waist turns
" steadily, theta1 = 0.1 t.
" Writes out/thesis/fig3_9.csv (t, theta1..3, thetadot1..3 every 0.01 s) and
" out/thesis/fig3_9.svg (theta1..3 against time, as captioned in the thesis).
MACRO fig3_9
thesis_arm 0.5
par G: 0
init thetadot1: 0.1
simu 0 10 0.01
export out/thesis/fig3_9.csv
split 1 1
mark
plot theta1 theta2 theta3
axes h 't [s]' v 'theta [rad]'
legend
text 'Fig. 3.9 The angular positions, G = 0, thetadot1(0) = 0.1 1/s'
hcopy out/thesis/fig3_9.svg
END
