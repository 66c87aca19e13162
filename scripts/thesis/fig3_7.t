" Thesis Fig. 3.7: as Fig. 3.6 with a very light elbow link (m3 = 1e-3; the
" thesis's m3 = 0 makes M singular): the shoulder swings as a compound
" pendulum about -pi/2.
" Writes out/thesis/fig3_7.csv and .svg (see shoulder_case.t).
MACRO fig3_7
shoulder_case 1e-3 fig3_7 3.7 ', m3 = 1e-3 (thesis: 0)'
END
