" A plain command file: load, set, simulate, show, export.
syst decay
error 1e-10
par k: 1
simu 0 2 0.5
disp x k
export out/decay.csv
export out/decay.d x
