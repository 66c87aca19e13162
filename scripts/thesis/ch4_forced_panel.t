" One panel of Figs. 4.24-4.26: the Bode magnitude of G (thetatip against
" the input tau) of section 4.6's experimental beam (EI = 842.285 N m^2,
" L = 0.727 m, rho = 2.45 kg/m, hinged: I0 = m = 0) by the exact model,
" torqued at the hub (drawn first, lighter) and forced at a = a_value m
" from the hinge (tau then the force's moment F a), 2000 frequencies from
" 10 to 10^4 rad/s, in panel `panel` of a `rows` x 1 figure. Prints the
" first poles and zeros of both.
MACRO ch4_forced_panel a_value rows panel title
syst beam_exact
par EI: 842.285
par L: 0.727
par rho: 2.45
linearize tau -> thetatip
write 'torqued: poles, zeros'
poles 8
zeros 6
bode 10 1e4 2000
split rows 1 panel
mark
plot dB
par a: a_value
write 'forced at a =' a 'poles, zeros'
poles 8
zeros 6
bode 10 1e4 2000
show dB
axes h 'omega [rad/s]' v '|G| [dB]'
legend bottom left
text '$title'
END
