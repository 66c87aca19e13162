MACRO run_decay rate file
syst decay
error 1e-10
par k: rate
simu 0 1 0.25
export file
disp k x
END
