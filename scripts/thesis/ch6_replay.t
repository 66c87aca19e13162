CONNECTING SYSTEM ch6_replay  " the motor (m) driven open loop by a recorded drive (d)
" For the output-error fits of ch6_oe: the table d replays the control
" signal the fit was given, held over each sample as the DSC-1 held it.
u[m] = y[d]
END
