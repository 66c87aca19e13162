" Thesis Figs. 4.24-4.26, section 4.6: the experimental hinged-free beam
" (EI = 842.285 N m^2, L = 0.727 m, rho = 2.45 kg/m) driven by a force at
" a from the hinge (Fig. 4.23), by the exact model. Fig. 4.24 compares the
" thesis's measurements with the exact model; the measurements are not
" published anywhere we have (only the figure, whose plot the OCR lost), so
" this figure shows the exact model alone, torqued and forced at the
" thesis's a = 0.005 m. The thesis measured the tip's acceleration,
" |theta_end''| / |tau| = omega^2 |G|: 40 log10(omega) dB above the
" curves drawn here. Figs. 4.25-4.26: forced at a = 0.05 and 0.20 m
" against torqued.
MACRO ch4_experiment
split 1 1
ch4_forced_panel 0.005 1 1 'Fig. 4.24 The experimental beam by the exact model: torqued (lighter) and forced at a = 0.005 m'
export out/thesis/fig4_24.csv omega dB phase
hcopy out/thesis/fig4_24.svg
split 1 1
ch4_forced_panel 0.05 1 1 'Fig. 4.25 Forced model (a = 0.05 m) and torqued exact model (lighter)'
hcopy out/thesis/fig4_25.svg
split 1 1
ch4_forced_panel 0.20 1 1 'Fig. 4.26 Forced model (a = 0.20 m) and torqued exact model (lighter)'
hcopy out/thesis/fig4_26.svg
END
