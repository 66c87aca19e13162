" Thesis Figs. 4.21-4.22: section 4.5's beam of eight rigid parts joined by
" springs, beam_springs(8), against the exact model, EI = 50 and 200 (unit
" beam, m = 0). The thesis's "seven springs" are eight parts on a hub
" without inertia; beam_springs needs I0 > 0 (the first spring joins hub
" and beam), so both models here have I0 = 1e-6 kg m^2: the hub's own mode
" is then at 2.1e4 rad/s (EI = 50), beyond the plot, and the exact model's
" first poles are the pinned-free ones to 2e-5. Upper panel: k by eq. 4-38,
" lower: by eq. 4-38a.
MACRO ch4_springs
split 1 1
ch4_versus_exact beam_springs(8) 50 1e-6 2 1 'Fig. 4.21 Exact model (lighter) and eight parts, k = (n+1) EI/L (4-38), EI = 50'
ch4_versus_exact beam_springs(8,a) 50 1e-6 2 2 'k = n EI/L (4-38a)'
hcopy out/thesis/fig4_21.svg
split 1 1
ch4_versus_exact beam_springs(8) 200 1e-6 2 1 'Fig. 4.22 Exact model (lighter) and eight parts, k = (n+1) EI/L (4-38), EI = 200'
ch4_versus_exact beam_springs(8,a) 200 1e-6 2 2 'k = n EI/L (4-38a)'
hcopy out/thesis/fig4_22.svg
END
