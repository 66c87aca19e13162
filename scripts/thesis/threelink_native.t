" Thesis chapter 3 with the native arm block: each case of section 3.3.3
" (Figs. 3.5-3.13) runs with the arm computed by the block's Newton-Euler
" and articulated-body dynamics beside the parsed listings ThreeLinkSys,
" MQValue and ConnectingSys, and prints the largest difference of the joint
" angles (rad). Figs. 3.8 and 3.12 are chaotic: compared up to 6.8 s and
" 2.7 s, where independent solutions still agree.
MACRO threelink_native
"           m3    tau1 tau2 tau3 G   theta2(0) thetadot1(0) window
write 'Fig 3.5'
native_case 0.5   0    0    0    9.8 0     0    10
write 'Fig 3.6'
native_case 0.5   0    0    0    9.8 -1.55 0    10
write 'Fig 3.7'
native_case 1e-3  0    0    0    9.8 -1.55 0    10
write 'Fig 3.8'
native_case 0.5   0    0    0    9.8 0     0.1  6.8
write 'Fig 3.9'
native_case 0.5   0    0    0    0   0     0.1  10
write 'Fig 3.10'
native_case 0.5   0.1  0    0    0   -1    0    10
write 'Fig 3.11'
native_case 0.5   0.1  5.88 0.98 9.8 0     0    10
write 'Fig 3.12'
native_case 0.5   0.1  5.88 1    9.8 0     0    2.7
write 'Fig 3.13'
native_case 0.5   0.1  2    0.1  9.8 0     0    10
END
