" The three-link arm of thesis section 3.3.3, set up for its figures:
" the three listings (ThreeLinkSys, MQValue, ConnectingSys) with the masses
" and inertias of thesis_pars.t (uniform thin rods, the elbow's mass mass3).
MACRO thesis_arm mass3: 0.5
syst ThreeLinkSys MQValue ConnectingSys
thesis_pars mass3
store theta1 theta2 theta3 thetadot1 thetadot2 thetadot3
" Tight tolerances: the figures are compared with independent reference runs
" (angles to 1e-6 rad; at 1e-10 the chaotic cases drift by up to 2e-4 rad).
algor dopri45
error 1e-12 1e-14
END
