" One panel of a chapter-4 frequency-response figure: the Bode magnitude of
" G (the tip angle thetatip against the hub torque) of the unit beam of
" section 4.2.2 with bending stiffness EI_value, by the block `model`
" (beam_exact: from the transcendental G itself; beam_modal(8): eight
" cantilever modes), 2000 frequencies from 10 to 10^4 rad/s, drawn in panel
" `panel` of a 2 x 1 figure. Keeps the run for export.
MACRO ch4_bode_panel model EI_value panel title
syst $model
par EI: EI_value
linearize tau -> thetatip
bode 10 1e4 2000
split 2 1 panel
mark
plot dB
axes h 'omega [rad/s]' v '|G| [dB]'
legend off
text '$title'
END
