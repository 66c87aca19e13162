CONTINUOUS SYSTEM dsc_plant_a  " a0 y'' + a1 y' + a2 y = u, driven by the dsc1 block
INPUT u
OUTPUT y
STATE y yd
DER dy dyd
dy = yd
dyd = (u - a1*yd - a2*y)/a0
a0: 0.8
a1: 3
a2: 0.5
END
