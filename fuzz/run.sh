#!/usr/bin/env bash
# Runs each libFuzzer harness of fuzz/ for a fixed number of executions (make fuzz).
# Usage: fuzz/run.sh BUILD_DIR RUNS
# Corpora: BUILD_DIR/corpus/<reader>/ (grows from run to run), seeded from the shipped files
# (scenarios/*.toml and fuzz/seeds/scenario/ for the scenario reader; data/airfoils/*.pol and
# tests/polar/data/*.pol for the polar reader; fuzz/seeds/checkpoint/ for the checkpoint reader). A crash, leak, sanitizer report, uncaught
# exception or failed property leaves its input in BUILD_DIR/artifacts/<reader>/ and makes the
# script fail: fix it and keep the input in tests/fuzz/regressions/<reader>/ (make test runs it).
set -uo pipefail
build=${1:?build dir}
runs=${2:-100000}
here=$(cd "$(dirname "$0")/.." && pwd)
status=0
summary=()
for reader in scenario polar checkpoint; do
  exe="$build/fuzz/${reader}_fuzz"
  [[ -x "$exe" ]] || { echo "fuzz: $exe not built" >&2; exit 1; }
  corpus="$build/corpus/$reader"
  art="$build/artifacts/$reader"
  mkdir -p "$corpus" "$art"
  case $reader in
    scenario) seeds=("$here"/scenarios/*.toml "$here"/fuzz/seeds/scenario/*) ;;
    polar) seeds=("$here"/data/airfoils/*.pol "$here"/tests/polar/data/*.pol) ;;
    checkpoint) seeds=("$here"/fuzz/seeds/checkpoint/*) ;;
  esac
  max_len=16384
  [[ $reader == checkpoint ]] && max_len=131072  # the seed of a real run is ~100 kB
  cp -n "${seeds[@]}" "$corpus"/ 2>/dev/null
  dict=()
  [[ -f "$here/fuzz/$reader.dict" ]] && dict=(-dict="$here/fuzz/$reader.dict")
  log="$build/$reader.log"
  echo "fuzz: $reader: $runs executions (log: $log)"
  ASAN_OPTIONS=detect_leaks=1 "$exe" -runs="$runs" -max_len=$max_len -timeout=20 -rss_limit_mb=4096 \
    -print_final_stats=1 -artifact_prefix="$art/" "${dict[@]}" "$corpus" > "$log" 2>&1
  rc=$?
  done_line=$(grep -E '^Done [0-9]+ runs' "$log" | tail -1)
  found=$(find "$art" -type f | wc -l)
  summary+=("$reader: ${done_line:-no 'Done' line (rc $rc)}; findings in $art: $found")
  if [[ $rc -ne 0 || $found -ne 0 ]]; then status=1; tail -30 "$log"; fi
done
printf '%s\n' "${summary[@]}"
exit $status
