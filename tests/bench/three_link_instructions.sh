#!/bin/sh
# The interpreted three-link arm (thesis listings compiled to a tape)
# against the same model hand-coded in C++, counted by callgrind
# (deterministic, unlike time on a shared machine), within the same run:
#   rhs parsed / hand   instructions per right-hand side (the tape against
#                       compiled code, at one state)
#   run parsed / hand   whole BDF runs at 1e-10 (issue 10's target: the
#                       parsed arm with the tapes' AD Jacobian against the
#                       hand code with difference quotients, at most 1)
# Usage: three_link_instructions.sh THREE_LINK_BENCH [MAX_RUN_RATIO]
# Exits 1 when run parsed / hand exceeds the bound; skips (77) without
# valgrind.
set -eu
bench=$1
max_run=${2:-}
. "$(dirname "$0")/callgrind_total.sh"

rhs=$(per_call "$bench" rhs 2000)
rhs_hand=$(per_call "$bench" rhs-hand 2000)
run=$(total "$bench" bdf-ad 1)
run_hand=$(total "$bench" bdf-hand 1)
echo "instructions per right-hand side:  parsed $rhs  hand $rhs_hand"
echo "instructions of one BDF run (10 s, 1e-10):  parsed $run  hand $run_hand"
echo "rhs parsed / hand = $(ratio "$rhs" "$rhs_hand")"
# Four digits: the two runs are within a few parts in 10^4.
run_ratio=$(ratio "$run" "$run_hand" 4)
echo "run parsed / hand = $run_ratio"
if [ -n "$max_run" ] && awk "BEGIN { exit !($run_ratio > $max_run) }"; then
  echo "run parsed / hand above $max_run"
  exit 1
fi
exit 0
