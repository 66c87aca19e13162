" Thesis Fig. 3.5: no torques, the arm starts at rest and horizontal and falls
" under gravity; the waist stays put, the shoulder swings down and back.
" Writes out/thesis/fig3_5.csv (t, theta1..3, thetadot1..3 every 0.01 s) and
" out/thesis/fig3_5.svg (theta1..3 against time, as captioned in the thesis).
MACRO fig3_5
thesis_arm 0.5
simu 0 10 0.01
export out/thesis/fig3_5.csv
split 1 1
mark
plot theta1 theta2 theta3
axes h 't [s]' v 'theta [rad]'
legend
text 'Fig. 3.5 The angular positions, G = 9.8'
hcopy out/thesis/fig3_5.svg
END
