" Every figure and table of the thesis that Clyde reproduces, in one run:
" writes out/thesis/*.csv and *.svg (copied to docs/figures/ for
" docs/reproduction.md).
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
ch5
END
