#!/bin/sh
# dyngen's three-link system (ThreeLinkGen.t, `motion` from
# scripts/thesis/three_link_sym.dh) against the hand-repaired listings
# ThreeLinkSys, MQValue and ConnectingSys on Fig. 3.5, counted by callgrind
# (deterministic, unlike time on a shared machine):
#   rhs     instructions per right-hand side at one state
#   bdf     one BDF run, 10 s at 1e-10, the tapes' AD Jacobian
#   dopri   one run at the figures' settings (dopri45, 1e-12 1e-14)
# Usage: dyngen_three_link.sh THREE_LINK_BENCH [MAX_RUN_RATIO]
# Exits 1 when a run's generated / listings ratio exceeds the bound; skips
# (77) without valgrind.
set -eu
bench=$1
max_run=${2:-}
. "$(dirname "$0")/callgrind_total.sh"

rhs=$(per_call "$bench" rhs 2000)
rhs_gen=$(per_call "$bench" rhs-gen 2000)
bdf=$(total "$bench" bdf-ad 1)
bdf_gen=$(total "$bench" bdf-ad-gen 1)
dopri=$(total "$bench" dopri 1)
dopri_gen=$(total "$bench" dopri-gen 1)
echo "instructions per right-hand side:      listings $rhs  generated $rhs_gen  ratio $(ratio "$rhs_gen" "$rhs")"
echo "one BDF run (10 s, 1e-10):             listings $bdf  generated $bdf_gen  ratio $(ratio "$bdf_gen" "$bdf")"
echo "one dopri45 run (10 s, 1e-12 1e-14):   listings $dopri  generated $dopri_gen  ratio $(ratio "$dopri_gen" "$dopri")"
status=0
if [ -n "$max_run" ]; then
  for r in "$(ratio "$bdf_gen" "$bdf")" "$(ratio "$dopri_gen" "$dopri")"; do
    if awk "BEGIN { exit !($r > $max_run) }"; then
      echo "generated / listings $r above $max_run"
      status=1
    fi
  done
fi
exit $status
