#!/usr/bin/env bash
# SIGTERM / SIGINT during `flapsim run`: the run stops after its current step with exit 128 +
# signal, summary.json says "interrupted" with the step reached, and timeseries.csv holds every
# step up to it (io/interrupt.hpp). Two signals in a row end the process at once.
# Usage: interrupt_test.sh FLAPSIM_EXE
set -euo pipefail
exe=${1:?flapsim executable}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export OMP_WAIT_POLICY=passive

run() {  # a coupled run long enough to be interrupted (coarse grid, many periods)
  "$exe" run scenarios/default.toml --set resolution.h=0.07 --set time.periods=40 \
    --set wake.cv_box=false --set wake.frozen=false --no-plots --quiet -j 1 --out "$1" \
    > "$1.log" 2>&1 &
  pid=$!
}

wait_rows() {  # until the time series of run $1 (process $3) has $2 data rows (120 s at most)
  for _ in $(seq 1200); do
    if [[ -f "$1/timeseries.csv" ]] && (( $(wc -l < "$1/timeseries.csv") > $2 )); then return 0; fi
    kill -0 "$3" 2> /dev/null || break
    sleep 0.1
  done
  echo "no rows in $1/timeseries.csv"; cat "$1.log"; exit 1
}

for sig in TERM INT; do
  out="$tmp/$sig"
  run "$out"
  wait_rows "$out" 5 "$pid"
  kill -s $sig "$pid"
  set +e; wait "$pid"; rc=$?; set -e
  want=$((128 + $(kill -l $sig)))
  [[ $rc -eq $want ]] || { echo "SIG$sig: exit $rc, expected $want"; cat "$out.log"; exit 1; }
  /usr/bin/python3 - "$out" <<'PY'
import csv, json, sys
out = sys.argv[1]
s = json.load(open(out + "/summary.json"))
assert s["status"] == "interrupted", s["status"]
step = s["interrupted"]["step"]
rows = list(csv.reader(open(out + "/timeseries.csv")))
assert all(len(r) == len(rows[0]) for r in rows), "a truncated row"
# one row per completed step (rows of step 0 .. step-1), nothing after the interruption
assert len(rows) - 1 == step, (len(rows) - 1, step)
assert "results" not in s, "an interrupted run reports no results"
print("interrupted at step", step, "with", len(rows) - 1, "rows: ok")
PY
done

# Two signals: the second one ends the process at once, the summary stays "running". (Two
# different signals: two of the same kind sent at once may merge into one delivery.)
out="$tmp/twice"
run "$out"
wait_rows "$out" 2 "$pid"
kill -s TERM "$pid"; kill -s INT "$pid"
set +e; wait "$pid"; rc=$?; set -e
[[ $rc -eq 143 || $rc -eq 130 ]] || { echo "two signals: exit $rc, expected 130 or 143"; exit 1; }
grep -q '"status": "running"' "$out/summary.json" || { echo "two signals: summary written"; exit 1; }
echo "two signals: exit $rc, summary untouched: ok"
