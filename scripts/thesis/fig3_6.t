" Thesis Fig. 3.6: as Fig. 3.5 but the shoulder starts nearly vertical
" (theta2(0) = -1.55): the elbow moves much less.
" Writes out/thesis/fig3_6.csv (t, theta1..3, thetadot1..3 every 0.01 s) and
" out/thesis/fig3_6.svg (theta2 above, theta1 and theta3 below, against time,
" as captioned in the thesis).
MACRO fig3_6
thesis_arm 0.5
init theta2: -1.55
simu 0 10 0.01
export out/thesis/fig3_6.csv
" The shoulder's swing (0.02 rad either side of -1.571) gets a panel of its
" own, so that the shape the thesis compares with a cosine shows.
split 2 1
mark
plot theta2
" Its axis names it.
axes h 't [s]' v 'theta2 [rad]'
legend off
text 'Fig. 3.6 The angular positions, G = 9.8, theta2(0) = -1.55'
split 2 1 2
mark
plot theta1 theta3
axes h 't [s]' v 'theta [rad]'
legend
text 'waist and elbow'
hcopy out/thesis/fig3_6.svg
END
