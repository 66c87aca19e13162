" One chapter-4 pole-zero map: the unit beam of section 4.2.2 with bending
" stiffness EI_value, the channel from the hub torque to `output` (thetatip
" for G, theta for G1), its first ten poles (x) and zeros (o), written to
" out/thesis/fig4_N.csv and .svg for N = fig.
MACRO ch4_pzmap_panel EI_value output fig title
syst beam_exact
par EI: EI_value
linearize tau -> $output
pzmap 10
split 1 1
mark
plot pole zero
axes h 'real [1/s]' v 'imaginary [rad/s]'
text '$title'
export out/thesis/fig4_$fig.csv
hcopy out/thesis/fig4_$fig.svg
END
