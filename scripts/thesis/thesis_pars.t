" Section 3.3.3's masses and inertias for the parsed listings: uniform thin
" rods m = (5, 1, mass3) kg, l = (0.3, 0.5, 0.4) m, G = 9.8 m/s^2; a rod's
" inertia about its own axis is zero, about the other two m l^2/12.
" (Qualified by [MQValue], so that other systems loaded beside it may have
" parameters of the same names.)
MACRO thesis_pars mass3
par m1[MQValue]: 5
par m2[MQValue]: 1
par m3[MQValue]: mass3
par G[MQValue]: 9.8
par I1X[MQValue]: 5*0.3^2/12
par I1Y[MQValue]: 0
par I1Z[MQValue]: 5*0.3^2/12
par I2X[MQValue]: 0
par I2Y[MQValue]: 1*0.5^2/12
par I2Z[MQValue]: 1*0.5^2/12
par I3X[MQValue]: 0
par I3Y[MQValue]: mass3*0.4^2/12
par I3Z[MQValue]: mass3*0.4^2/12
END
