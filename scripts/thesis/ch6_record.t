CONTINUOUS SYSTEM ch6_record  " the DSC-1's record of its control signal
" The controller's output v as the DSC-1 records it, within -125..+150
" (thesis section 6.2.4: the range of the amplifier's -12..+12 V).
INPUT v
OUTPUT ur
ur = max(-125, min(150, v))
END
