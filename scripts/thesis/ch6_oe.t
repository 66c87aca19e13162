" The output-error fit of one chapter 6 case (beyond the thesis): the
" motor simulated open loop from the recorded drive, written by ch6_case or
" ch6_import to out/thesis/ch6_$tag.csv (column u), its five parameters
" fitted by Levenberg-Marquardt so that its angle matches the measured one
" (the column `measured` of the latest simulation, which ch6_case's and
" ch6_import's loops are), started from the last `ident ls` estimates.
MACRO ch6_oe tag measured
syst m=dcmotor d=table(out/thesis/ch6_$tag.csv,u) ch6_replay
ident oe a0 a1 a2 f1 f2 -> y[m] = measured start ls
END
