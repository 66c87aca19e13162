" One comparison of Figs. 4.17-4.18 and 4.21-4.22: the Bode magnitude of G
" (thetatip against the hub torque) of the exact model (drawn first,
" lighter) and of an approximate block `model` (beam_modal(8),
" beam_springs(8), ...) of the same beam, EI = EI_value, hub inertia
" I0_value, 2000 frequencies from 10 to 10^4 rad/s, in panel `panel` of a
" `rows` x 1 figure; then the first 18 poles of each (the peaks of |G| are
" at the poles: docs/reproduction.md compares them). The approximation's
" Bode is the last run, for export.
MACRO ch4_versus_exact model EI_value I0_value rows panel title
syst beam_exact
par EI: EI_value
par I0: I0_value
linearize tau -> thetatip
write 'exact, EI =' EI 'I0 =' I0
poles 18
bode 10 1e4 2000
split rows 1 panel
mark
plot dB
syst $model
par EI: EI_value
par I0: I0_value
linearize tau -> thetatip
write 'approximation, EI =' EI 'I0 =' I0
poles 18
bode 10 1e4 2000
show dB
axes h 'omega [rad/s]' v '|G| [dB]'
legend bottom left
text '$title'
END
