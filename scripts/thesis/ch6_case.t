" One closed-loop case of thesis chapter 6: the motor of section 6.2.3
" (theta = [0.8 3 0.5 26 10], the dcmotor defaults) under the DSC-1 (dsc1:
" 1/256 s, u within -125..+150) with gain kp, the demand a square wave of
" +-amplitude rad and the given period, 8 s (2049 samples). The recorded
" control signal ur (ch6_record) is what the fits use; with over > 1 the
" amplifier drives the motor up to `over` times the recorded limits
" (section 6.2.4: 12.5 V where the record stops at 12 V). Then the five-
" parameter fit, the open-loop comparison written to
" out/thesis/ch6_$tag.csv and .svg (the thesis's Figs. $figs), and the fit
" with a2 = 0. The motor's own a2 is 0.5 unless a2true says. Between
" the two, the output-error fit from the first one's estimates (ch6_oe).
MACRO ch6_case kp tag figs amplitude: 2 period: 2 over: 1 a2true: 0.5
syst m=dcmotor c=dsc1 sq=square ch6_record ch6_loop
par a2[m]: a2true
par Kp[c]: kp
par umin[c]: -125*over
par umax[c]: 150*over
par amplitude[sq]: amplitude
par period[sq]: period
store y[m] w[m] u[c] v[c] ur stuck[m]
simu 0 8 0.00390625
write 'case $tag: Kp =' kp 'demand +-' amplitude 'rad, period' period 's, amplifier limits x' over 'and true a2 =' a2true
ident ls dcmotor ur -> y[m]
export out/thesis/ch6_$tag.csv u y y_model y_error
split 2 1 1
mark
plot y y_model
axes h 't [s]' v 'y [rad]'
legend
text 'Figs. $figs Measured (simulated) and open-loop model outputs, Kp = $kp'
split 2 1 2
plot u
axes h 't [s]' v 'u (recorded)'
hcopy out/thesis/ch6_$tag.svg
ch6_oe $tag y[m]
ident ls dcmotor ur -> y[m] fix a2
END
