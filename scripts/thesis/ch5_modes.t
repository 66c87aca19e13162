" The cantilever's mode shapes (thesis Fig. 5.1; beam_modal's modes,
" eq. 4-22 normalised by eq. 4-23) as functions of x along a unit beam
" (L = 1): the time of this system is x. Mode r is
"   Phi_r(x) = cosh(l x) - cos(l x) - s (sinh(l x) - sin(l x)),
"   s = (cosh(l L) + cos(l L))/(sinh(l L) + sin(l L)),  l = lambda_r,
" with lambda_r L the r-th root of cos(x) cosh(x) + 1 = 0 (eq. 4-30),
" given here to 10 digits (ch5_fig5_1.t prints the equation's residual at
" each, and tests/thesis/chapter4_test.cpp checks them against
" beam_modal's and beam_exact's frequencies). This Phi_r has
" integral_0^L Phi_r^2 dx = L (so rho Phi_r^2 integrates to the mass,
" eq. 4-23); the integrals are states, to show it.
CONTINUOUS SYSTEM modeshape
STATE n1 n2 n3
DER dn1 dn2 dn3
TIME x
OUTPUT phi1 phi2 phi3
phi1 = cosh(l1*x) - cos(l1*x) - s1*(sinh(l1*x) - sin(l1*x))
phi2 = cosh(l2*x) - cos(l2*x) - s2*(sinh(l2*x) - sin(l2*x))
phi3 = cosh(l3*x) - cos(l3*x) - s3*(sinh(l3*x) - sin(l3*x))
dn1 = phi1^2
dn2 = phi2^2
dn3 = phi3^2
r1 = cos(l1*L)*cosh(l1*L) + 1
r2 = cos(l2*L)*cosh(l2*L) + 1
r3 = cos(l3*L)*cosh(l3*L) + 1
s1 = (cosh(l1*L) + cos(l1*L))/(sinh(l1*L) + sin(l1*L))
s2 = (cosh(l2*L) + cos(l2*L))/(sinh(l2*L) + sin(l2*L))
s3 = (cosh(l3*L) + cos(l3*L))/(sinh(l3*L) + sin(l3*L))
l1 = 1.8751040687/L
l2 = 4.6940911330/L
l3 = 7.8547574382/L
L: 1
END
