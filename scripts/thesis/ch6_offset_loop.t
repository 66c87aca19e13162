CONNECTING SYSTEM ch6_offset_loop  " ch6_loop with the amplifier's offset in the drive
" The motor gets dsc1's drive, u + V_out0/kamp (section 6.2.2: the
" amplifier's -0.73 V at a zero control signal), while the record is u.
w[c] = y[sq]
y[c] = y[m]
u[m] = drive[c]
v[ch6_record] = v[c]
END
