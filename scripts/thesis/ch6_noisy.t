CONNECTING SYSTEM ch6_noisy   " the loop of ch6_loop, measured with noise (nz)
w[c] = y[sq]
y[c] = y[m]
u[m] = u[c]
v[ch6_record] = v[c]
ang[ch6_sensor] = y[m]
n[ch6_sensor] = y[nz]
uin[ch6_sensor] = ur[ch6_record]
END
