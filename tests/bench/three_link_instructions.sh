#!/bin/sh
# The interpreted three-link arm (thesis listings compiled to a tape)
# against the same model hand-coded in C++, counted by callgrind
# (deterministic, unlike time on a shared machine), within the same run:
#   rhs parsed / hand   instructions per right-hand side (the tape against
#                       compiled code, at one state)
#   run parsed / hand   whole BDF runs at 1e-10 (issue 10's target: the
#                       parsed arm with the tapes' AD Jacobian against the
#                       hand code with difference quotients, at most 1),
#                       the parsed tape compiled by the JIT (and, for
#                       comparison, interpreted)
# Usage: three_link_instructions.sh THREE_LINK_BENCH [MAX_RUN_RATIO]
# Exits 1 when run parsed / hand exceeds the bound; skips (77) without
# valgrind.
set -eu
bench=$1
max_run=${2:-}
. "$(dirname "$0")/callgrind_total.sh"

# The parsed arm's tape interpreted (CLYDE_JIT=off) and compiled by the JIT
# at its first evaluation (now), which the counts leave out.
export CLYDE_JIT
CLYDE_JIT=off
rhs_tape=$(per_call "$bench" rhs 2000)
run_tape=$(total "$bench" bdf-ad 1)
CLYDE_JIT=now
rhs=$(per_call "$bench" rhs 2000)
run=$(total "$bench" bdf-ad 1)
rhs_hand=$(per_call "$bench" rhs-hand 2000)
run_hand=$(total "$bench" bdf-hand 1)
echo "instructions per right-hand side:  parsed $rhs (interpreted $rhs_tape)  hand $rhs_hand"
echo "instructions of one BDF run (10 s, 1e-10):  parsed $run (interpreted $run_tape)  hand $run_hand"
echo "rhs parsed / hand = $(ratio "$rhs" "$rhs_hand")  (interpreted $(ratio "$rhs_tape" "$rhs_hand"))"
# Four digits: the two runs are within a few parts in 10^4.
run_ratio=$(ratio "$run" "$run_hand" 4)
echo "run parsed / hand = $run_ratio  (interpreted $(ratio "$run_tape" "$run_hand" 4))"
if [ -n "$max_run" ] && awk "BEGIN { exit !($run_ratio > $max_run) }"; then
  echo "run parsed / hand above $max_run"
  exit 1
fi
exit 0
