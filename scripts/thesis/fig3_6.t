" Thesis Fig. 3.6: as Fig. 3.5 but the shoulder starts nearly vertical
" (theta2(0) = -1.55): the elbow moves much less.
" Writes out/thesis/fig3_6.csv (t, theta1..3, thetadot1..3 every 0.01 s) and
" out/thesis/fig3_6.svg (theta1..3 against time).
MACRO fig3_6
thesis_arm 0.5
init theta2: -1.55
simu 0 10 0.01
export out/thesis/fig3_6.csv
plot theta1 theta2 theta3
text 'Fig. 3.6: no torques; theta2(0) = -1.55'
hcopy out/thesis/fig3_6.svg
END
