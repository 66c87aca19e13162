" Thesis Figs. 4.15-4.18: section 4.3's model by cantilever modes,
" beam_modal(8), of the unit beam of section 4.2.2 (L = rho = 1,
" I0 = m = 0). Figs. 4.15-4.16: its Bode magnitude of G for EI = 50, 100,
" 200 and 300; Figs. 4.17-4.18: against the exact model's for EI = 50 and
" 200, with the poles (where the peaks are) of both printed.
MACRO ch4_modal
split 1 1
ch4_bode_panel beam_modal(8) 50 1 'Fig. 4.15 The F-R of G by eight cantilever modes, EI = 50'
ch4_bode_panel beam_modal(8) 100 2 'EI = 100'
hcopy out/thesis/fig4_15.svg
split 1 1
ch4_bode_panel beam_modal(8) 200 1 'Fig. 4.16 The F-R of G by eight cantilever modes, EI = 200'
ch4_bode_panel beam_modal(8) 300 2 'EI = 300'
hcopy out/thesis/fig4_16.svg
split 1 1
ch4_versus_exact beam_modal(8) 50 0 1 1 'Fig. 4.17 Exact model (lighter) and eight cantilever modes, EI = 50'
export out/thesis/fig4_17.csv omega dB phase
hcopy out/thesis/fig4_17.svg
split 1 1
ch4_versus_exact beam_modal(8) 200 0 1 1 'Fig. 4.18 Exact model (lighter) and eight cantilever modes, EI = 200'
export out/thesis/fig4_18.csv omega dB phase
hcopy out/thesis/fig4_18.svg
END
