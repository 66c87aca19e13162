#!/bin/sh
# Instructions of whole BDF runs with the model's Jacobian (automatic
# differentiation of the tapes) against CVODE's difference quotients and
# against the hand-coded arm, counted by callgrind (deterministic, unlike
# time on a shared machine), as ratios within the same run:
#   arm ad / hand     the parsed three-link arm (AD Jacobian) against the
#                     hand-coded C++ (difference quotients), BDF at 1e-10
#   arm dq / hand     the same parsed arm with difference quotients
#   beam ad / dq      springbeam(64), eta = 1e-4 s, one simulated second
# and the Newton systems through the half-size Schur complement with at most
# 200 steps between Jacobians (the defaults) against the whole LU with
# CVODE's 51 (as before), and with the Schur complement alone at 51:
#   arm ad / ad-whole, beam ad / ad-whole, beam ad-51 / ad-whole
# Usage: jacobian_instructions.sh THREE_LINK_BENCH BEAM_BENCH [MAX_ARM MAX_BEAM [MAX_SCHUR]]
# Exits 1 when arm ad / hand, beam ad / dq or beam ad / ad-whole exceeds its
# bound; skips (77) without valgrind.
set -eu
arm_bench=$1
beam_bench=$2
max_arm=${3:-}
max_beam=${4:-}
max_schur=${5:-}
. "$(dirname "$0")/callgrind_total.sh"

arm_ad=$(total "$arm_bench" bdf-ad 3)
arm_dq=$(total "$arm_bench" bdf-dq 3)
arm_hand=$(total "$arm_bench" bdf-hand 3)
arm_whole=$(total "$arm_bench" bdf-ad-whole 3)
beam_ad=$(total "$beam_bench" ad 1)
beam_dq=$(total "$beam_bench" dq 1)
beam_whole=$(total "$beam_bench" ad-whole 1)
beam_51=$(total "$beam_bench" ad-51 1)
echo "instructions:"
echo "  arm, 3 runs of 10 s:  ad $arm_ad  dq $arm_dq  hand $arm_hand  ad-whole $arm_whole"
echo "  beam, 1 s:            ad $beam_ad  dq $beam_dq  ad-whole $beam_whole  ad-51 $beam_51"
arm_ratio=$(ratio "$arm_ad" "$arm_hand")
echo "arm ad / hand = $arm_ratio"
echo "arm dq / hand = $(ratio "$arm_dq" "$arm_hand")"
beam_ratio=$(ratio "$beam_ad" "$beam_dq")
echo "beam ad / dq = $beam_ratio"
echo "arm ad / ad-whole = $(ratio "$arm_ad" "$arm_whole")"
schur_ratio=$(ratio "$beam_ad" "$beam_whole")
echo "beam ad / ad-whole = $schur_ratio"
echo "beam ad-51 / ad-whole = $(ratio "$beam_51" "$beam_whole")"
status=0
if [ -n "$max_arm" ] && awk "BEGIN { exit !($arm_ratio > $max_arm) }"; then
  echo "arm ad / hand above $max_arm"
  status=1
fi
if [ -n "$max_beam" ] && awk "BEGIN { exit !($beam_ratio > $max_beam) }"; then
  echo "beam ad / dq above $max_beam"
  status=1
fi
if [ -n "$max_schur" ] && awk "BEGIN { exit !($schur_ratio > $max_schur) }"; then
  echo "beam ad / ad-whole above $max_schur"
  status=1
fi
exit $status
