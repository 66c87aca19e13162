" Thesis Figs. 4.11-4.14: the frequency responses (Bode magnitude) and the
" impulse responses of the exact model's G = (Y(L)/L + Theta)/Gamma for the
" unit beam of section 4.2.2 (L = rho = 1, I0 = m = 0), EI = 50 and 100
" (Figs. 4.11, 4.13), 200 and 300 (4.12, 4.14). Writes
" out/thesis/fig4_11.svg ... fig4_14.svg and fig4_11.csv (EI = 100's Bode).
MACRO ch4_exact_g
split 1 1
ch4_bode_panel beam_exact 50 1 'Fig. 4.11 The frequency response of G, EI = 50'
ch4_bode_panel beam_exact 100 2 'EI = 100'
export out/thesis/fig4_11.csv omega dB phase
hcopy out/thesis/fig4_11.svg
split 1 1
ch4_bode_panel beam_exact 200 1 'Fig. 4.12 The frequency response of G, EI = 200'
ch4_bode_panel beam_exact 300 2 'EI = 300'
hcopy out/thesis/fig4_12.svg
split 1 1
ch4_impulse_panel 50 1 'Fig. 4.13 The impulse response of G, EI = 50'
ch4_impulse_panel 100 2 'EI = 100'
hcopy out/thesis/fig4_13.svg
split 1 1
ch4_impulse_panel 200 1 'Fig. 4.14 The impulse response of G, EI = 200'
ch4_impulse_panel 300 2 'EI = 300'
hcopy out/thesis/fig4_14.svg
END
