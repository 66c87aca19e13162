#!/bin/sh
# Instructions per right-hand side of the arm benchmark's cases, counted by
# callgrind (deterministic, unlike time on a shared machine), and the ratios
# against the baselines of the same run:
#   arm3 / parsed3      the arm block against the parsed closed form, n = 3
#   arm128mq / arm128   the arm with mq against without, n = 128
# Usage: rhs_instructions.sh ARM_RHS_BENCH [MAX_ARM_RATIO MAX_MQ_RATIO]
# Exits 1 when a ratio exceeds its bound; skips (77) without valgrind.
set -eu
bench=$1
max_arm=${2:-}
max_mq=${3:-}
command -v valgrind >/dev/null 2>&1 || { echo "valgrind not installed: skipped"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# per_call CASE CALLS: instructions per call of CASE.
per_call() {
  valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file="$dir/$1.out" \
    "$bench" --count "$1" "$2" >/dev/null 2>"$dir/$1.log" || { cat "$dir/$1.log"; exit 2; }
  total=$(sed -n 's/^summary: *//p' "$dir/$1.out")
  [ -n "$total" ] || total=$(sed -n 's/^totals: *//p' "$dir/$1.out")
  echo "$total $2" | awk '{ printf "%.0f", $1 / $2 }'
}

parsed3=$(per_call parsed3 2000)
arm3=$(per_call arm3 2000)
arm128=$(per_call arm128 50)
arm128mq=$(per_call arm128mq 50)
echo "instructions per right-hand side:"
echo "  parsed3   $parsed3   (the thesis listings, n = 3)"
echo "  arm3      $arm3   (syst arm, n = 3)"
echo "  arm128    $arm128   (syst arm(TABLE), random chain, n = 128)"
echo "  arm128mq  $arm128mq   (syst arm(TABLE,mq))"
arm_ratio=$(echo "$arm3 $parsed3" | awk '{ printf "%.3f", $1 / $2 }')
mq_ratio=$(echo "$arm128mq $arm128" | awk '{ printf "%.3f", $1 / $2 }')
echo "arm3 / parsed3 = $arm_ratio"
echo "arm128mq / arm128 = $mq_ratio"
status=0
if [ -n "$max_arm" ] && awk "BEGIN { exit !($arm_ratio > $max_arm) }"; then
  echo "arm3 / parsed3 exceeds $max_arm"
  status=1
fi
if [ -n "$max_mq" ] && awk "BEGIN { exit !($mq_ratio > $max_mq) }"; then
  echo "arm128mq / arm128 exceeds $max_mq"
  status=1
fi
exit $status
