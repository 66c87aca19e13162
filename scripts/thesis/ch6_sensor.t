CONTINUOUS SYSTEM ch6_sensor  " what a measurement records: the angle with noise
INPUT ang n uin
OUTPUT ym um
ym = ang + n
um = uin
END
