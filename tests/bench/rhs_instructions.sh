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
. "$(dirname "$0")/callgrind_total.sh"

parsed3=$(per_call "$bench" parsed3 2000)
arm3=$(per_call "$bench" arm3 2000)
arm128=$(per_call "$bench" arm128 50)
arm128mq=$(per_call "$bench" arm128mq 50)
echo "instructions per right-hand side:"
echo "  parsed3   $parsed3   (the thesis listings, n = 3)"
echo "  arm3      $arm3   (syst arm, n = 3)"
echo "  arm128    $arm128   (syst arm(TABLE), random chain, n = 128)"
echo "  arm128mq  $arm128mq   (syst arm(TABLE,mq))"
arm_ratio=$(ratio "$arm3" "$parsed3")
mq_ratio=$(ratio "$arm128mq" "$arm128")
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
