" Thesis section 4.2.2's table: the poles and zeros of G (and G1) of the
" unit beam for EI = 50, 100, 200 and 300 N m^2 beside eq. 4-18's
" pinned-free frequencies (ch4_pz_case.t prints each row). The thesis
" prints, for G:
"   EI = 50:  poles 0, +-109.02j, +-355.30j; zeros 79.10, 427.46
"   EI = 100: poles 0, +-154.18j, +-499.65j; zeros 111.87, 604.52
"   EI = 200: poles 0, +-218.05j, +-706.61j; zeros 158.20, 854.90
"   EI = 300: poles 0, +-267.05j, +-865.42j; zeros 193.80, 1047.1
" and eq. 4-18's 108.89, 353.55 / 154.00, 500.00 / 217.79, 707.11 /
" 266.74, 866.03, and says G1 has no zeros. docs/reproduction.md sets the
" two side by side.
MACRO ch4_table_4_2_2
ch4_pz_case 50
ch4_pz_case 100
ch4_pz_case 200
ch4_pz_case 300
END
