" Thesis Figs. 4.3-4.10: the pole-zero maps of G (tip angle, Figs. 4.3-4.6)
" and G1 (hub angle, Figs. 4.7-4.10) of the unit beam of section 4.2.2
" (L = rho = 1, I0 = m = 0) for EI = 50, 100, 200, 300, from beam_exact's
" transcendental transfer functions (`pzmap 10`: the first ten poles and
" zeros). Writes out/thesis/fig4_3.csv ... fig4_10.csv (re, pole, zero) and
" their figures.
MACRO ch4_pzmaps
ch4_pzmap_panel 50 thetatip 3 'Fig. 4.3 The poles (x) and zeros (o) of G, EI = 50'
ch4_pzmap_panel 100 thetatip 4 'Fig. 4.4 The poles (x) and zeros (o) of G, EI = 100'
ch4_pzmap_panel 200 thetatip 5 'Fig. 4.5 The poles (x) and zeros (o) of G, EI = 200'
ch4_pzmap_panel 300 thetatip 6 'Fig. 4.6 The poles (x) and zeros (o) of G, EI = 300'
ch4_pzmap_panel 50 theta 7 'Fig. 4.7 The poles (x) and zeros (o) of G1, EI = 50'
ch4_pzmap_panel 100 theta 8 'Fig. 4.8 The poles (x) and zeros (o) of G1, EI = 100'
ch4_pzmap_panel 200 theta 9 'Fig. 4.9 The poles (x) and zeros (o) of G1, EI = 200'
ch4_pzmap_panel 300 theta 10 'Fig. 4.10 The poles (x) and zeros (o) of G1, EI = 300'
END
