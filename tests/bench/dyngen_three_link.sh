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
ratio() { echo "$1 $2" | awk '{ printf "%.3f", $1 / $2 }'; }

rhs=$(echo "$(total rhs 2000) 2000" | awk '{ printf "%.0f", $1 / $2 }')
rhs_gen=$(echo "$(total rhs-gen 2000) 2000" | awk '{ printf "%.0f", $1 / $2 }')
bdf=$(total bdf-ad 1)
bdf_gen=$(total bdf-ad-gen 1)
dopri=$(total dopri 1)
dopri_gen=$(total dopri-gen 1)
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
