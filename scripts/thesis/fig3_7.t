" Thesis Fig. 3.7: as Fig. 3.6 with a very light elbow link (m3 = 1e-3; the
" thesis's m3 = 0 makes M singular): the shoulder swings as a compound
" pendulum about -pi/2.
" Writes out/thesis/fig3_7.csv (t, theta1..3, thetadot1..3 every 0.01 s) and
" out/thesis/fig3_7.svg (theta2 above, theta1 and theta3 below, against time,
" as captioned in the thesis).
MACRO fig3_7
thesis_arm 1e-3
init theta2: -1.55
simu 0 10 0.01
export out/thesis/fig3_7.csv
" The shoulder's swing (0.02 rad either side of -1.571) gets a panel of its
" own, so that the shape the thesis compares with a cosine shows.
split 2 1
mark
plot theta2
" Its axis names it.
axes h 't [s]' v 'theta2 [rad]'
legend off
text 'Fig. 3.7 The angular positions, G = 9.8, theta2(0) = -1.55, m3 = 1e-3 (thesis: 0)'
split 2 1 2
mark
plot theta1 theta3
axes h 't [s]' v 'theta [rad]'
legend
text 'waist and elbow'
hcopy out/thesis/fig3_7.svg
END
