" Thesis Figs. 4.19-4.20: section 4.4's Ritz-Kantorovitch model of order 6,
" beam_ritz(6) (nonlinear: large hub angles, centrifugal stiffening), of
" the unit beam of section 4.2.2 with EI = 50 (L = rho = 1, I0 = m = 0),
" under a unit hub torque from rest for 0.3 s, against the exact model's step
" response (beam_exact(20): the rigid body exact and the first 20 flexible
" modes with residues from G itself). Prints the largest difference of the
" tip angles (worst) and the end values; writes out/thesis/fig4_19.csv and
" .svg (the tip angles), fig4_20.svg (their difference, the flexible part).
MACRO ch4_ritz
syst ritz=beam_ritz(6) exact=beam_exact(20) ch4_ritz_push
store thetatip[ritz] thetatip[exact] ytip[ritz] ytip[exact] worst
algor dopri45
error 1e-10
simu 0 0.3 0.0001
disp thetatip[ritz] thetatip[exact] worst
export out/thesis/fig4_19.csv
split 1 1
mark
plot thetatip[ritz] thetatip[exact]
axes h 't [s]' v 'thetatip [rad]'
legend top left
text 'Fig. 4.19 The tip angle under a unit torque: Ritz n = 6 and the exact model, EI = 50'
hcopy out/thesis/fig4_19.svg
split 1 1
mark
plot ytip[ritz] ytip[exact]
axes h 't [s]' v 'ytip [m]'
legend bottom right
text 'Fig. 4.20 The tip deflection under a unit torque: Ritz n = 6 and the exact model'
hcopy out/thesis/fig4_20.svg
END
