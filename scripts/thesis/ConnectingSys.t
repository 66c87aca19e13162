" Thesis appendix, third listing: connects MQValue and ThreeLinkSys
" (the block structure of Fig. 3.4, section 3.3.2).
"
" Repaired from the thesis listing:
" - Nothing in the statements: `q1[ThreeLinkSys] = q1[MQValue]` connects the
"   inputs Q1..Q3 of ThreeLinkSys to the outputs Q1..Q3 of MQValue as printed,
"   names being case-insensitive.
" - Blank lines the OCR put between all lines removed. (Section 3.3.2 calls
"   the three programmes ThreeLink, CalculateMQ and ConTLandMQ; the listings
"   name them ThreeLinkSys, MQValue and ConnectingSys, kept here.)
CONNECTING SYSTEM ConnectingSys
"
"THIS IS THE CONNECTING PROGRAMME FOR CONNECTING THE PROGRAMS OF MQValue AND ThreeLinkSys.
"DEFINE THE SYSTEM'S TIME t.
time t
"THE CONNECTING ASSIGNMENTS.
q1[ThreeLinkSys] = q1[MQValue]
q2[ThreeLinkSys] = q2[MQValue]
q3[ThreeLinkSys] = q3[MQValue]
theta1[MQValue] = theta1[ThreeLinkSys]
theta2[MQValue] = theta2[ThreeLinkSys]
theta3[MQValue] = theta3[ThreeLinkSys]
thetadot1[MQValue] = thetadot1[ThreeLinkSys]
thetadot2[MQValue] = thetadot2[ThreeLinkSys]
thetadot3[MQValue] = thetadot3[ThreeLinkSys]
MM11[ThreeLinkSys] = MM11[MQValue]
MM12[ThreeLinkSys] = MM12[MQValue]
MM13[ThreeLinkSys] = MM13[MQValue]
MM21[ThreeLinkSys] = MM21[MQValue]
MM22[ThreeLinkSys] = MM22[MQValue]
MM23[ThreeLinkSys] = MM23[MQValue]
MM31[ThreeLinkSys] = MM31[MQValue]
MM32[ThreeLinkSys] = MM32[MQValue]
MM33[ThreeLinkSys] = MM33[MQValue]
end
"END OF THE PROGRAMME.
