" Thesis Fig. 3.7: as Fig. 3.6 with a very light elbow link (m3 = 1e-3; the
" thesis's m3 = 0 makes M singular): the shoulder swings as a compound
" pendulum about -pi/2.
" Writes out/thesis/fig3_7.csv (t, theta1..3, thetadot1..3 every 0.01 s) and
" out/thesis/fig3_7.svg (theta1..3 against time).
MACRO fig3_7
thesis_arm 1e-3
init theta2: -1.55
simu 0 10 0.01
export out/thesis/fig3_7.csv
plot theta1 theta2 theta3
text 'Fig. 3.7: m3 = 1e-3; theta2(0) = -1.55'
hcopy out/thesis/fig3_7.svg
END
