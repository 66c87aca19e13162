" One row of the table of thesis section 4.2.2: the unit beam (L = rho = 1,
" I0 = m = 0) of bending stiffness EI, pinned to a hub without inertia.
" Prints the first poles and zeros of G = (Y(L)/L + Theta)/Gamma (the tip
" angle, output thetatip) and of G1 = Theta/Gamma (the hub angle, theta),
" found by beam_exact from its transcendental transfer functions, and the
" pinned-free frequencies of eq. 4-18, omega = (n L)^2 sqrt(EI/rho)/L^2:
" once with the thesis's rounded (n L)^2 = 15.4 and 50.0, once with
" (beta L)^2 for the first two roots of tan(x) = tanh(x), 3.9266023120 and
" 7.0685827456 (tests/thesis/chapter4_test.cpp finds them by bisection).
MACRO ch4_pz_case EI_value
syst beam_exact
par EI: EI_value
write 'EI =' EI
write 'eq. 4-18, (nL)^2 = 15.4, 50.0:' 15.4*sqrt(EI/rho)/L^2 50.0*sqrt(EI/rho)/L^2
write 'eq. 4-18, pinned-free roots:' 3.9266023120^2*sqrt(EI/rho)/L^2 7.0685827456^2*sqrt(EI/rho)/L^2
linearize tau -> thetatip
write 'poles of G'
poles 6
write 'zeros of G'
zeros 4
linearize tau -> theta
write 'poles of G1'
poles 6
write 'zeros of G1'
zeros 4
END
