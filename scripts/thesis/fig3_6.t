" Thesis Fig. 3.6: as Fig. 3.5 but the shoulder starts nearly vertical
" (theta2(0) = -1.55): the elbow moves much less.
" Writes out/thesis/fig3_6.csv and .svg (see shoulder_case.t).
MACRO fig3_6
shoulder_case 0.5 fig3_6 3.6 ''
END
