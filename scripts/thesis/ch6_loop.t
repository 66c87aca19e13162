CONNECTING SYSTEM ch6_loop    " dsc1 (c) holding the motor (m) at a square demand (sq)
" Thesis section 6.2.2: the DSC-1 samples the angle every 1/256 s and
" drives the motor with its control signal u; ch6_record keeps the record.
w[c] = y[sq]
y[c] = y[m]
u[m] = u[c]
v[ch6_record] = v[c]
END
