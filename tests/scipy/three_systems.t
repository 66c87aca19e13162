" Clyde's side of the SciPy cross-check (tests/scipy/check_against_scipy.py):
" the three linear systems of tests/interpreter/analysis/linear_systems.hpp,
" two parsed and one a native ss block, their poles and zeros printed and
" their Bode, step and impulse responses exported.
syst msd
write 'poles msd'
poles
write 'zeros msd'
zeros
bode 0.01 100 50
export msd_bode.csv
step 6
export msd_step.csv
impulse 6
export msd_impulse.csv
syst plant
write 'poles plant'
poles
write 'zeros plant'
zeros
bode 0.01 100 50
export plant_bode.csv
step 6
export plant_step.csv
impulse 6
export plant_impulse.csv
syst g=ss(-1 0; 0 -2, 1 0; 0 1, 1 1; 0 1, 0 0; 0 1)
write 'poles mimo'
poles
write 'zeros mimo'
zeros
bode 0.01 100 50
export mimo_bode.csv
step 6
export mimo_step.csv
impulse 6
export mimo_impulse.csv
