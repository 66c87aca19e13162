" One panel of Figs. 4.13-4.14: the impulse response of G (the tip angle
" after a unit torque impulse at the hub) of the unit beam with bending
" stiffness EI_value, from beam_exact's modal expansion of G (20 modes),
" 0 to 0.2 s every 1e-4 s, in panel `panel` of a 2 x 1 figure.
MACRO ch4_impulse_panel EI_value panel title
syst beam_exact
par EI: EI_value
linearize tau -> thetatip
impulse 0.2 1e-4
split 2 1 panel
mark
plot thetatip
axes h 't [s]' v 'thetatip [rad]'
legend off
text '$title'
END
