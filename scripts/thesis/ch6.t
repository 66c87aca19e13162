" Thesis chapter 6, section 6.2: least-squares identification of the DC
" motor's friction (eq. 6-1, theta = [a0 a1 a2 f1 f2]) from its closed loop
" under the DSC-1 (eq. 6-8, 1/256 s), through the state-variable filter
" 1/(1 + s/20)^2. The thesis states neither the demand nor the filter: the
" demand here is a square wave of +-2 rad, period 2 s, over 8 s. Cases:
" the test of section 6.2.3 (the true theta = [0.8 3 0.5 26 10]; the thesis
" found [0.7751 2.8477 0.4992 26.0115 9.9955]) at Kp = 100, 200 and 300,
" each also with a2 = 0, and a motor whose a2 is 0; the same with the amplifier going 12.5/12 beyond
" the recorded limits (section 6.2.4's explanation of its f2 at Kp = 300);
" a demand the motor sticks at for long (+-1 rad, period 4 s); the
" amplifier's offset V_out0 of section 6.2.2 in the drive (ch6_offset); an
" imported noisy measurement (ch6_import). Each writes
" out/thesis/ch6_*.csv and .svg: the open-loop comparison of Figs. 6.4-6.9.
MACRO ch6
write 'section 6.2.3: the simulated loop, true theta = [0.8 3 0.5 26 10]'
ch6_case 100 kp100 '6.4, 6.5'
ch6_case 200 kp200 '6.6, 6.7'
ch6_case 300 kp300 '6.8, 6.9'
write 'section 6.2.4: a motor without the term in y (a2 = 0), as the thesis assumes its is'
ch6_case 100 a2zero '6.4, 6.5' 2 2 1 0
write 'section 6.2.4: the amplifier reaches 12.5 V where the record stops at 12 V'
ch6_case 100 amp100 '6.4, 6.5' 2 2 12.5/12
ch6_case 200 amp200 '6.6, 6.7' 2 2 12.5/12
ch6_case 300 amp300 '6.8, 6.9' 2 2 12.5/12
write 'sticking: a demand of +-1 rad, period 4 s, the motor stuck short of it for long'
ch6_case 100 stick '(sticking)' 1 4
write 'section 6.2.2: the amplifier offset V_out0 in the drive, not in the record'
ch6_offset
ch6_import
END
