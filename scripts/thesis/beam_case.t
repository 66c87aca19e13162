" One spring-beam case of thesis section 5.4: the beam of n rigid parts
" (springs by eq. 4-38, or 4-38a with rule a) released from the straight
" horizontal pose under gravity. Prints the spring stiffness, the first
" eigenfrequency of the chain linearised about the straight pose, and the
" frequency of the end point's transient; writes out/thesis/ch5_$name.csv
" and .svg, titled as the thesis's Fig. $fig.
MACRO beam_case n rule name fig
syst springbeam($n,$rule)
store ey
algor dopri45
error 1e-8
simu 0 0.5 0.0001
disp k omega1
freq ey
export out/thesis/ch5_$name.csv
split 1 1
mark
plot ey
axes h 't [s]' v 'ey [m]'
legend
text 'Fig. $fig The end-point transient response of adding $n springs (eq. $rule)'
hcopy out/thesis/ch5_$name.svg
END
