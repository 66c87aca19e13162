" Thesis Fig. 3.7: as Fig. 3.6 with a very light elbow link (m3 = 1e-3; the
" thesis's m3 = 0 makes M singular): the shoulder swings as a compound
" pendulum about -pi/2.
" Writes out/thesis/fig3_7.csv (t, theta1..3, thetadot1..3 every 0.01 s).
MACRO fig3_7
thesis_arm 1e-3
init theta2: -1.55
simu 0 10 0.01
export out/thesis/fig3_7.csv
END
