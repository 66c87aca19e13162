" Thesis Fig. 3.8: as Fig. 3.5 with the waist turning at first
" (thetadot1(0) = 0.1 rad/s).
" Writes out/thesis/fig3_8.csv (t, theta1..3, thetadot1..3 every 0.01 s) and
" out/thesis/fig3_8.svg (theta1..3 against time, as captioned in the thesis).
MACRO fig3_8
thesis_arm 0.5
init thetadot1: 0.1
simu 0 10 0.01
export out/thesis/fig3_8.csv
split 1 1
mark
plot theta1 theta2 theta3
axes h 't [s]' v 'theta [rad]'
legend
text 'Fig. 3.8 The angular positions, G = 9.8, thetadot1(0) = 0.1 1/s'
" Chaotic: independent accurate solutions part after 6.8 s (docs/reproduction.md).
mark h 6.8 'not reproducible after 6.8 s'
hcopy out/thesis/fig3_8.svg
END
