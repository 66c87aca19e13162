" Thesis appendix, second listing: M(theta)^-1 and Q(theta, thetadot) of
" eq. 3-1 for the three-link arm of section 3.3 (symbolic form 3.3.1 a).
"
" Repaired from the thesis listing:
" - Parameters printed `I1:0.3 I2:0.5 I3:0.4` are the link lengths l1 l2 l3
"   (OCR read l as I; the formulas read l2, l3; the values are section
"   3.3.1 b)'s lengths).
" - Inertias printed l1Y, l2X, l2Y, l2Z, l3X, l3Y, l3Z in M111..M33 are I1Y..I3Z
"   (OCR read I as l; the parameter list declares I1X..I3Z).
" - Angles printed in TeX (theta_2, \dot{theta}_1) are theta2, thetadot1, ...
" - M11..M33, DETM and the cofactors MM11..MM33 needed only those fixes; the
"   listing's M22 has I2Z, which confirms that section 3.3.1 a)'s M(2,2),
"   printed with 4 I2x, is a typo for 4 I2z.
" - Q11..Q33 are garbled beyond reading (m_3^3 for m3*l3^2, thetadot1^4 for
"   thetadot1*4, lost l2*l3 factors and parentheses). They are rebuilt from
"   section 3.3.1 a), term by term in the listing's split, with a)'s two
"   errors repaired: Q(1,1)'s first term has sin 2(theta2+theta3), not cos
"   (b) prints sin, and Q1 must be dM11/dt * thetadot1); Q(2,1) lacks the
"   term ((m2+4 m3) l2^2 - 4 I2X + 4 I2Y) thetadot1^2 sin 2 theta2 that b)
"   shows (5833 sin 2 theta2) and the listing has as Q23.
" - Values as printed: I2Y, I2Z, I3Y, I3Z are m l^2/12 rounded to three
"   digits, G is 9.801. The figures of section 3.3.3 use m = 5, 1, 0.5,
"   G = 9.8 and thin rods; set them with PAR.
" Every formula here is checked against a numerical Newton-Euler evaluation
" (eqs. 2-1..2-12) in tests/model/three_link_test.cpp.
CONTINUOUS SYSTEM MQValue
"
"THIS SYSTEM CALCULATES THE TERMS OF M(theta)^-1, AND Q(theta, thetadot).
"INPUT THE ANGLES AND THEIR FIRST DERIVATIVES.
input theta1 theta2 theta3 thetadot1 thetadot2 thetadot3
"OUTPUT THE TERMS OF M(theta)^-1, AND Q(theta, thetadot).
output MM11 MM12 MM13 MM21 MM22 MM23 MM31 MM32 MM33 Q1 Q2 Q3
"WHERE MMij IS THE TERM OF iTH ROW jTH COLUMN OF M(theta)^-1.
"Qi IS iTH TERM OF Q(theta, thetadot).
"DEFINE THE SYSTEM'S TIME t.
time t
"THE ASSIGNMENTS BELOW ARE THE TERMS OF M(theta) AND Q(theta, thetadot).
M111 = cos(2*(theta2+theta3))*(m3*l3^2-4*I3X+4*I3Y)
M112 = cos(2*theta2)*(m2*l2^2+4*m3*l2^2-4*I2X+4*I2Y)
M113 = 4*cos(theta3)*m3*l2*l3+4*cos(2*theta2+theta3)*m3*l2*l3+m2*l2^2
M114 = 4*m3*l2^2+m3*l3^2+8*I1Y+4*I2X+4*I2Y+4*I3X+4*I3Y
M11 = (M111+M112+M113+M114)/8
M12 = 0
M13 = 0
M21 = 0
M22 = (cos(theta3)*l3+l2)*m3*l2+(m2*l2^2+m3*l3^2)/4+I2Z+I3Z
M23 = (2*cos(theta3)*m3*l2*l3+m3*l3^2+4*I3Z)/4
M31 = 0
M32 = (2*cos(theta3)*m3*l2*l3+m3*l3^2+4*I3Z)/4
M33 = (m3*l3^2+4*I3Z)/4
DETM = M11*(M22*M33-M23*M32)+M21*(M32*M13-M12*M33)+M31*(M12*M23-M22*M13)
MM11 = (M22*M33-M23*M32)/DETM
MM12 = (M32*M13-M12*M33)/DETM
MM13 = (M12*M23-M22*M13)/DETM
MM21 = (M23*M31-M21*M33)/DETM
MM22 = (M11*M33-M31*M13)/DETM
MM23 = (M21*M13-M11*M23)/DETM
MM31 = (M21*M32-M22*M31)/DETM
MM32 = (M12*M31-M11*M32)/DETM
MM33 = (M11*M22-M21*M12)/DETM
Q11 = -sin(2*(theta2+theta3))*thetadot1*m3*l3^2*(thetadot2+thetadot3)
Q12 = sin(2*(theta2+theta3))*thetadot1*4*(I3X-I3Y)*(thetadot2+thetadot3)
Q13 = 2*sin(2*theta2+theta3)*m3*l2*l3*thetadot1*(-2*thetadot2-thetadot3)
Q14 = sin(2*theta2)*thetadot1*thetadot2*(-l2^2*(m2+4*m3)+4*I2X-4*I2Y)
Q15 = -2*sin(theta3)*m3*l2*l3*thetadot1*thetadot3
Q1 = (Q11+Q12+Q13+Q14+Q15)/4
Q21 = sin(2*(theta2+theta3))*thetadot1*thetadot1*(m3*l3^2-4*I3X+4*I3Y)
Q22 = 4*sin(2*theta2+theta3)*m3*l2*l3*thetadot1*thetadot1
Q23 = sin(2*theta2)*thetadot1*thetadot1*((m2+4*m3)*l2^2-4*I2X+4*I2Y)
Q24 = 4*sin(theta3)*m3*l2*l3*thetadot3*(-2*thetadot2-thetadot3)
Q25 = 4*cos(theta2)*G*l2*(m2+2*m3)+4*cos(theta2+theta3)*G*m3*l3
Q2 = (Q21+Q22+Q23+Q24+Q25)/8
Q31 = sin(2*(theta2+theta3))*thetadot1*thetadot1*(m3*l3^2-4*I3X+4*I3Y)
Q32 = m3*l3*(2*sin(2*theta2+theta3)*l2*thetadot1*thetadot1+4*cos(theta2+theta3)*G)
Q33 = 2*sin(theta3)*m3*l2*l3*(thetadot1*thetadot1+2*thetadot2*thetadot2)
Q3 = (Q31+Q32+Q33)/8
"GIVE THE VALUES OF ALL CONSTANTS.
l1:0.3
l2:0.5
l3:0.4
m1:25
m2:5
m3:10
G:9.801
I1X:0.1875
I1Y:0
I1Z:0.1875
I2X:0
I2Y:0.104
I2Z:0.104
I3X:0
I3Y:0.133
I3Z:0.133
end
"END OF THE PROGRAMME.
