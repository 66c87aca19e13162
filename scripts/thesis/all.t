" Every figure and table of the thesis that Clyde reproduces, in one run:
" writes out/thesis/*.csv and *.svg (copied to docs/figures/ for
" docs/reproduction.md): chapters 3, 4, 5 and 6.
MACRO all
fig3_5
fig3_6
fig3_7
fig3_8
fig3_9
fig3_10
fig3_11
fig3_12
fig3_13
threelink_native
ch4_table_4_2_2
ch4_pzmaps
ch4_exact_g
ch4_modal
ch4_ritz
ch4_springs
ch4_experiment
ch5
ch5_fig5_1
ch6
END
