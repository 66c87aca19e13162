" The three-link arm of thesis section 3.3.3, set up for its figures:
" the three listings (ThreeLinkSys, MQValue, ConnectingSys) with uniform thin
" rods m = (5, 1, mass3) kg, l = (0.3, 0.5, 0.4) m, G = 9.8 m/s^2. A rod's
" inertia about its own axis is zero, about the other two m l^2/12.
MACRO thesis_arm mass3
syst ThreeLinkSys MQValue ConnectingSys
par m1: 5
par m2: 1
par m3: mass3
par G: 9.8
par I1X: 5*0.3^2/12
par I1Y: 0
par I1Z: 5*0.3^2/12
par I2X: 0
par I2Y: 1*0.5^2/12
par I2Z: 1*0.5^2/12
par I3X: 0
par I3Y: mass3*0.4^2/12
par I3Z: mass3*0.4^2/12
store theta1 theta2 theta3 thetadot1 thetadot2 thetadot3
" Tight tolerances: the figures are compared with independent reference runs
" (angles to 1e-6 rad; at 1e-10 the chaotic cases drift by up to 2e-4 rad).
algor dopri45
error 1e-12 1e-14
END
