" Thesis section 6.2.2's offset: the amplifier's output is V_out0 = -0.73 V
" (-8.3646 in units of u) when the control signal is 0. A motor driven by
" u + c (c = V_out0/kamp) but identified from the recorded u obeys eq. 6-1
" with f1 - c for f1 and f2 + c for f2 while turning (u + c - F = ...):
" the fit takes the offset for friction, f1 8.36 higher and f2 8.36 lower.
" The loop of ch6_case at Kp = 100, written to out/thesis/ch6_offset.csv.
MACRO ch6_offset
syst m=dcmotor c=dsc1 sq=square ch6_record ch6_offset_loop
par amplitude[sq]: 2
par period[sq]: 2
store y[m] w[m] u[c] v[c] ur stuck[m]
simu 0 8 0.00390625
write 'case offset: Kp = 100 demand +- 2 rad, period 2 s, the drive offset by' offset[c]/kamp[c]
ident ls dcmotor ur -> y[m]
export out/thesis/ch6_offset.csv u y y_model y_error
ident ls dcmotor ur -> y[m] fix a2
END
