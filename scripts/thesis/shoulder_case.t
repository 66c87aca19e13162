" The shoulder-nearly-vertical case of thesis Figs. 3.6 and 3.7: the arm of
" thesis_arm with elbow mass mass3 released with theta2(0) = -1.55. Writes
" out/thesis/$name.csv (t, theta1..3, thetadot1..3 every 0.01 s) and
" out/thesis/$name.svg (theta2 above, theta1 and theta3 below, against time),
" titled `Fig. $fig The angular positions, G = 9.8, theta2(0) = -1.55$extra`.
MACRO shoulder_case mass3 name fig extra
thesis_arm mass3
init theta2: -1.55
simu 0 10 0.01
export out/thesis/$name.csv
" The shoulder's swing (0.02 rad either side of -1.571) gets a panel of its
" own, so that the shape the thesis compares with a cosine shows.
split 2 1
mark
plot theta2
" Its axis names it.
axes h 't [s]' v 'theta2 [rad]'
legend off
text 'Fig. $fig The angular positions, G = 9.8, theta2(0) = -1.55$extra'
split 2 1 2
mark
plot theta1 theta3
axes h 't [s]' v 'theta [rad]'
legend
text 'waist and elbow'
hcopy out/thesis/$name.svg
END
