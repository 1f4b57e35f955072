# Functions of the resume tests (resume_test.sh, resume_flight_test.sh), sourced with $exe (the
# flapsim executable) and $tmp (a scratch folder, its uninterrupted runs in $tmp/REF) set.

# wait_file RUN PID FILE: until run folder RUN (process PID) holds FILE, e.g. its first
# checkpoint (120 s at most).
wait_file() {
  for _ in $(seq 2400); do
    [[ -f "$1/$3" ]] && return 0
    kill -0 "$2" 2> /dev/null || break
    sleep 0.05
  done
  echo "no $3 in $1"; cat "$1.log"; exit 1
}

# compare RUN REF FILE...: the files of RUN and REF byte for byte, and the numbers of their
# summary.json.
compare() {
  local run=$1 ref=$2 f
  shift 2
  for f in "$@"; do
    cmp -s "$ref/$f" "$run/$f" || { echo "$run/$f differs from the uninterrupted run's"; exit 1; }
  done
  /usr/bin/python3 - "$ref/summary.json" "$run/summary.json" <<'PY'
import json, sys
# Fields that legitimately differ: wall-clock times and dates, the file the scenario was read
# from (the resumed run reads OUT/scenario.resolved.toml), the record of the resumption.
skip = ("wall", "times", "started_utc", "scenario_file", "cost_share", "resumed", "checkpoint")
def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if not any(s in k for s in skip)}
    return [strip(v) for v in x] if isinstance(x, list) else x
a, b = (strip(json.load(open(p))) for p in sys.argv[1:3])
assert a["status"] == "ok", a["status"]
assert a == b, "summary.json numbers differ from the uninterrupted run's"
PY
}

# resume RUN: `flapsim run --resume RUN` must succeed.
resume() {
  "$exe" run --resume "$1" --no-plots --quiet -j 1 > "$1.resume.log" 2>&1 ||
    { cat "$1.resume.log"; exit 1; }
}

# stop_term RUN PID: SIGTERM, which must end the run with exit 143.
stop_term() {
  local rc
  kill -TERM "$2"
  set +e; wait "$2"; rc=$?; set -e
  [[ $rc -eq 143 ]] || { echo "SIGTERM: exit $rc"; cat "$1.log"; exit 1; }
}

# stop_kill PID: SIGKILL.
stop_kill() {
  kill -9 "$1" 2> /dev/null || true
  set +e; wait "$1"; set -e
}
