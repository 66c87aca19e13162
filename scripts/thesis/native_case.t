" One chapter-3 case run twice at once: by the parsed listings and by the
" arm block (default chain: the same thin-rod arm), with the largest
" difference of the joint angles up to `window` seconds kept in `worst`.
MACRO native_case mass3 tau1 tau2 tau3 gravity theta2_0 thetadot1_0 window
syst ThreeLinkSys MQValue ConnectingSys arm arm_check
thesis_pars mass3
par G: gravity
par m3[arm]: mass3
par gz: -gravity
par torque1: tau1
par torque2: tau2
par torque3: tau3
par until: window
init theta2: theta2_0
init q2[arm]: theta2_0
init thetadot1: thetadot1_0
init qd1[arm]: thetadot1_0
store theta1 theta2 theta3 q1[arm] q2[arm] q3[arm] worst
algor dopri45
error 1e-12 1e-14
simu 0 10 0.01
disp worst
END
