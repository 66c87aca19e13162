" Thesis chapter 6 with measured data: the thesis's data files (Kp = 100,
" 200, 300) are not available, so this makes a measurement: the Kp = 100
" loop of ch6_case with the angle measured with seeded Gaussian noise of
" sigma rad held over each sample (noise), written with the recorded
" control signal to out/thesis/ch6_measured.csv; then, as for a real
" measurement, `syst meas=FILE` imports it, a simulation over its time at
" its sample interval stores its rows, and `ident ls` fits them, then
" `ident oe` from its estimates (ch6_oe).
MACRO ch6_import sigma: 0.001 seed: 6
syst m=dcmotor c=dsc1 sq=square nz=noise ch6_record ch6_sensor ch6_noisy
par amplitude[sq]: 2
par period[sq]: 2
par sigma[nz]: sigma
par seed[nz]: seed
store ym um
simu 0 8 0.00390625
export out/thesis/ch6_measured.csv ym um
syst meas=out/thesis/ch6_measured.csv
store ym um
simu 0 8 0.00390625
write 'measured data: Kp = 100, angle noise sigma =' sigma 'rad, seed' seed
ident ls dcmotor um -> ym
export out/thesis/ch6_import.csv u y y_model y_error
split 2 1 1
mark
plot y y_model
axes h 't [s]' v 'y [rad]'
legend
text 'Imported noisy measurement (Kp = 100) and open-loop model'
split 2 1 2
plot y_error
axes h 't [s]' v 'y - y_model [rad]'
hcopy out/thesis/ch6_import.svg
ch6_oe import ym
ident ls dcmotor um -> ym fix a2
END
