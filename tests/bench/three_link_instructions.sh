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
command -v valgrind >/dev/null 2>&1 || { echo "valgrind not installed: skipped"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# total CASE RUNS: instructions of RUNS repetitions of CASE.
total() {
  valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file="$dir/$1.out" \
    "$bench" --count "$1" "$2" >/dev/null 2>"$dir/$1.log" || { cat "$dir/$1.log"; exit 2; }
  t=$(sed -n 's/^summary: *//p' "$dir/$1.out")
  [ -n "$t" ] || t=$(sed -n 's/^totals: *//p' "$dir/$1.out")
  echo "$t"
}

rhs=$(echo "$(total rhs 2000) 2000" | awk '{ printf "%.0f", $1 / $2 }')
rhs_hand=$(echo "$(total rhs-hand 2000) 2000" | awk '{ printf "%.0f", $1 / $2 }')
run=$(total bdf-ad 1)
run_hand=$(total bdf-hand 1)
echo "instructions per right-hand side:  parsed $rhs  hand $rhs_hand"
echo "instructions of one BDF run (10 s, 1e-10):  parsed $run  hand $run_hand"
echo "rhs parsed / hand = $(echo "$rhs $rhs_hand" | awk '{ printf "%.3f", $1 / $2 }')"
# Four digits: the two runs are within a few parts in 10^4.
run_ratio=$(echo "$run $run_hand" | awk '{ printf "%.4f", $1 / $2 }')
echo "run parsed / hand = $run_ratio"
if [ -n "$max_run" ] && awk "BEGIN { exit !($run_ratio > $max_run) }"; then
  echo "run parsed / hand above $max_run"
  exit 1
fi
exit 0
