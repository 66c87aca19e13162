# Sourced by the callgrind benchmarks (jacobian_instructions.sh,
# rhs_instructions.sh, three_link_instructions.sh, dyngen_three_link.sh) as
# `. "$(dirname "$0")/callgrind_total.sh"`: skips the benchmark (77, CTest's
# SKIP_RETURN_CODE) without valgrind, gives it a temporary directory $dir
# removed on exit, and the functions that count instructions with callgrind.
# The benchmarks start counting at what they measure (--collect-atstart=no:
# CALLGRIND_TOGGLE_COLLECT around the runs), so that set-up is left out.
command -v valgrind >/dev/null 2>&1 || { echo "valgrind not installed: skipped"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# total BENCH CASE RUNS: instructions of RUNS repetitions of CASE of BENCH
# (`BENCH --count CASE RUNS`). On failure it prints the run's log on stderr
# (stdout is what its caller captures) and exits 2, which `x=$(total ...)`
# passes on under set -e.
total() {
  valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file="$dir/$2.out" \
    "$1" --count "$2" "$3" >/dev/null 2>"$dir/$2.log" || { cat "$dir/$2.log" >&2; exit 2; }
  t=$(sed -n 's/^summary: *//p' "$dir/$2.out")
  [ -n "$t" ] || t=$(sed -n 's/^totals: *//p' "$dir/$2.out")
  echo "$t"
}

# per_call BENCH CASE CALLS: instructions per call of CASE, rounded.
per_call() {
  n=$(total "$1" "$2" "$3") || exit $?
  echo "$n $3" | awk '{ printf "%.0f", $1 / $2 }'
}

# ratio A B [DIGITS]: A / B to DIGITS decimals (3 unless given).
ratio() { echo "$1 $2 ${3:-3}" | awk '{ printf "%.*f", $3, $1 / $2 }'; }
