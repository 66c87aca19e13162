" Thesis appendix, "The Programmes for the Simulation of a Three Rigid Link
" Manipulator", first listing: theta, thetadot and thetadotdot of eq. 3-1.
"
" Repaired from the thesis listing:
" - The constants were printed `t1:0 t2:0 t3:0`, but the equations read
"   torque1, torque2, torque3 and nothing reads t1..t3 (a typo or OCR slip);
"   they are now `torque1: 0` etc. (appendix, ThreeLinkSys).
" - OCR had set the comments' M(theta)^-1 and Q(theta, thetadot) as TeX;
"   written out in plain text. Blank lines the OCR put between all lines
"   removed. Nothing else changed: as printed, no OUTPUT line (the
"   connecting system reads the states).
CONTINUOUS SYSTEM ThreeLinkSys
"
"THIS IS THE SYSTEM FOR SOLVING THE EQUATION (3-1).
"INPUT THE TERMS OF M(theta)^-1, AND Q(theta, thetadot),
"MMij IS THE TERM OF iTH ROW jTH COLUMN OF M(theta)^-1,
"Qi IS THE iTH TERM OF Q(theta, thetadot).
input MM11 MM12 MM13 MM21 MM22 MM23 MM31 MM32 MM33 Q1 Q2 Q3
"DEFINE STATES AND DERIVATIVES.
state theta1 theta2 theta3 thetadot1 thetadot2 thetadot3
der dtheta1 dtheta2 dtheta3 dthetadot1 dthetadot2 dthetadot3
"DEFINE THE SYSTEM'S TIME t.
time t
"THE EQUATION OF (3-1).
dtheta1 = thetadot1
dtheta2 = thetadot2
dtheta3 = thetadot3
dthetadot1 = MM11*(torque1-Q1)+MM12*(torque2-Q2)+MM13*(torque3-Q3)
dthetadot2 = MM21*(torque1-Q1)+MM22*(torque2-Q2)+MM23*(torque3-Q3)
dthetadot3 = MM31*(torque1-Q1)+MM32*(torque2-Q2)+MM33*(torque3-Q3)
"GIVE THE VALUES OF ALL CONSTANTS.
torque1: 0
torque2: 0
torque3: 0
end
"END OF THE PROGRAMME.
