" Thesis Fig. 5.1: the first three mode shapes of the cantilever, the modes
" beam_modal builds its model from, along the unit beam (ch5_modes.t: x
" is the system's time). Prints the integral of each Phi_r^2 (1 = L: eq.
" 4-23's normalisation), the residual of eq. 4-30 at each root, and the
" clamped beam's frequencies (lambda_r L)^2 sqrt(EI/rho)/L^2 for EI = 50
" beside beam_exact's zeros of G1 (the hub held still is the cantilever,
" docs/reproduction.md). Writes out/thesis/fig5_1.csv and .svg.
MACRO ch5_fig5_1
syst ch5_modes
store phi1 phi2 phi3
algor dopri45
error 1e-12
simu 0 1 0.001
disp n1 n2 n3 r1 r2 r3
write 'cantilever frequencies, EI = 50:' l1^2*sqrt(50) l2^2*sqrt(50) l3^2*sqrt(50)
export out/thesis/fig5_1.csv
split 1 1
mark
mark v 0
plot phi1 phi2 phi3
axes h 'x/L' v 'Phi'
legend top left
text 'Fig. 5.1 The first three mode shapes of the cantilevered beam'
hcopy out/thesis/fig5_1.svg
syst beam_exact
linearize tau -> theta
write 'zeros of G1 (EI = 50)'
zeros 6
END
