" Thesis chapter 5, section 5.4: a steel beam (E = 200 GPa, I = h^3 b / 12 =
" 0.01^3 0.02 / 12 m^4 (printed 1.667e-9),
" rho = 1.56 kg/m, L = 0.6 m) modelled as n rigid parts joined by n springs
" (the first at the clamp). For each case: the spring stiffness, the first
" eigenfrequency of the chain linearised about the straight pose, and the
" frequency of the end point's transient after release under gravity
" (mean crossings and spectral peak). The cantilever's first natural
" frequency is 3.5160/L^2 sqrt(EI/rho) (1.87510 squared, the first root of
" cos(b) cosh(b) = -1; the thesis rounds it to 3.515); the thesis reads 114.8, 91.4, 120.7
" and 123.8 rad/s off its Figs. 5.3-5.6.
" Then n = 2 ... 64: the linearised frequency converges to the cantilever's,
" and the transients of n = 8 ... 64 confirm it. Those beams are stiff (their
" highest modes reach 1.2e6 rad/s, all set ringing by the release), so they
" run with a little material damping, eta = 1e-4 s (damping ratio 0.7 % in
" the first mode, which moves its frequency by 2.5e-5 relative), under bdf,
" which can then step over the stiff modes once they have died out.
MACRO ch5
write 'cantilever, first natural frequency:' 3.5160/0.6^2*sqrt(200e9*0.01^3*0.02/12/1.56) 'rad/s'
write 'n = 2, eq. 4-38 (thesis: k = 1666 N m, 114.8 rad/s)'
beam_case 2 4-38 n2 5.3
write 'n = 2, eq. 4-38a (thesis: k = 1111 N m, 91.4 rad/s)'
beam_case 2 a n2a 5.4
write 'n = 3, eq. 4-38 (thesis: 120.7 rad/s)'
beam_case 3 4-38 n3 5.5
write 'n = 4, eq. 4-38 (thesis: 123.8 rad/s)'
beam_case 4 4-38 n4 5.6
write 'convergence of the linearised frequency to the cantilever (eq. 4-38)'
let n = 2
label more
syst springbeam($n)
simu 0 1e-5 1e-5
write 'n =' n 'omega1 =' omega1 'rad/s'
let n = 2*n
if n <= 64 goto more
write 'the transients, with material damping eta = 1e-4 s (eq. 4-38)'
let n = 8
label transient
syst springbeam($n)
par eta: 1e-4
store ey
algor bdf
error 1e-8
simu 0 0.5 0.0001
write 'n =' n 'omega1 =' omega1 'rad/s'
freq ey
let n = 2*n
if n <= 64 goto transient
END
