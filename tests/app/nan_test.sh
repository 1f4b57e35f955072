#!/usr/bin/env bash
# No silent NaN, no tumbling bird passed off as a result. A NaN written into a solver's state (core/fault.hpp: FLAPSIM_FAULT=site@n) must
# stop the run at that step with exit 1, "status": "failed" in summary.json, and a reason that
# names the step and the quantity. One run per kind family and site:
#   the coupled bird (ibis-fixed; the free flight of ibis-trim), the lifting line alone
#   (elliptic-wing), the lines in the flow (elliptic-wing-vpm), the flow alone (vortex-ring),
#   the multibody alone (multibody-energy, which names the time: it has no step loop).
# Usage: nan_test.sh FLAPSIM_EXE
set -euo pipefail
exe=${1:?flapsim executable}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export OMP_WAIT_POLICY=passive
coarse=(--set resolution.h=0.1 --set resolution.line_points=9 --set domain.half_width=1.1
        --set domain.half_height=1.0)
fails=0

# expect NAME SITE@N QUANTITY SUMMARY_DIR -- command...: the command must fail as described.
expect() {
  local name=$1 fault=$2 quantity=$3 dir=$4
  shift 5
  set +e
  FLAPSIM_FAULT=$fault "$@" > "$tmp/$name.log" 2>&1
  local rc=$?
  set -e
  if ! /usr/bin/python3 - "$dir/summary.json" "$rc" "$quantity" "$name" <<'PY'
import json, re, sys
path, rc, quantity, name = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
s = json.load(open(path))
reason = s.get("reason", "")
problems = []
if rc != 1: problems.append(f"exit {rc}, expected 1")
if s["status"] != "failed": problems.append(f"status {s['status']!r}")
if quantity not in reason: problems.append(f"reason does not name {quantity!r}")
# (the multibody checks integrate without a step loop of their own: they name the time)
if not re.search(r"step \d+|at t = ", reason): problems.append("reason names neither step nor time")
if "results" in s: problems.append("a failed run reports results")
if problems:
    print(f"{name}: " + "; ".join(problems) + f"\n  reason: {reason}")
    sys.exit(1)
print(f"{name}: {reason}")
PY
  then
    cat "$tmp/$name.log"
    fails=$((fails + 1))
  fi
}

run_default() {  # the coupled bird with its body held (make run's scenario, coarse)
  "$exe" run scenarios/default.toml "${coarse[@]}" --set time.periods=1 --no-plots -q -j 1 \
    --out "$1"
}
for site in circulation:lifting-line particles:velocity body:multibody loads:aerodynamic; do
  s=${site%%:*} q=${site#*:}
  expect "ibis-fixed.$s" "$s@5" "$q" "$tmp/fixed_$s" -- run_default "$tmp/fixed_$s"
done
# The free flight: a NaN in the freed body's state, after the release.
expect ibis-trim.body body@600 multibody "$tmp/trim" -- "$exe" run scenarios/ibis_trim.toml \
  "${coarse[@]}" --set control.hold_periods=1 --set trim.free_periods=1 --set wake.periods=1 \
  --set output.field_phases=0 --no-plots -q -j 1 --out "$tmp/trim"
expect elliptic-wing.circulation circulation@3 lifting-line "$tmp/ew/elliptic-wing" -- \
  "$exe" validate elliptic-wing --quick -q -j 1 --out "$tmp/ew"
expect elliptic-wing-vpm.particles particles@3 velocity "$tmp/ewv/elliptic-wing-vpm" -- \
  "$exe" validate elliptic-wing-vpm --quick -q -j 1 --out "$tmp/ewv"
expect vortex-ring.particles particles@2 velocity "$tmp/ring/vortex-ring" -- \
  "$exe" validate vortex-ring --quick -q -j 1 --out "$tmp/ring"
expect multibody-energy.body body@10 multibody "$tmp/mb/multibody-energy" -- \
  "$exe" validate multibody-energy --quick -q -j 1 --out "$tmp/mb"
# A diverging controller: with the short, water-density body (a tenth of the pitch inertia)
# and loops after each period the freed pitch runs away within a few free periods
# (docs/control.md, "Pitch"); the run fails naming the step, not a tumbling bird with numbers.
expect ibis-trim.tumble none free "$tmp/tumble" -- "$exe" run scenarios/ibis_trim.toml \
  "${coarse[@]}" --set control.hold_periods=2 --set trim.free_periods=10 --set wake.periods=1 \
  --set body.length=0.18 --set control.update=period --set gait.blend_time=0.25 \
  --set output.field_phases=0 --no-plots -q -j 1 --out "$tmp/tumble"
# Several birds on one flow: a NaN in one bird's circulation stops the formation run.
expect formation.circulation circulation@30 lifting-line "$tmp/formation" -- "$exe" run \
  scenarios/formation.toml "${coarse[@]}" --set resolution.cfl=2 --set wake.periods=0.3 \
  --set time.periods=1 --set formation.solo=false \
  --set 'formation.bird=[{name = "leader"}, {name = "follower", dx = 1.25}]' \
  --no-plots -q -j 1 --out "$tmp/formation"
# A held bird the domain does not hold (its wing tips within 3 h of the grid's edge at h =
# 10 cm with the default half width and height) is bad input: exit 2 naming the domain keys,
# no results.
set +e
"$exe" run scenarios/default.toml --set resolution.h=0.1 --set resolution.line_points=9 \
  --set time.periods=1 --set wake.cv_box=false --no-plots -q -j 1 --out "$tmp/small" \
  > "$tmp/small.log" 2>&1
rc=$?
set -e
if [ "$rc" != 2 ] || ! grep -q "domain.half_width" "$tmp/small.log" ||
   grep -q '"results"' "$tmp/small/summary.json"; then
  echo "domain too small: exit $rc, expected 2 naming domain.half_width with no results"
  cat "$tmp/small.log"
  fails=$((fails + 1))
else
  echo "domain too small: exit 2 ($(grep -o 'error: .*' "$tmp/small.log" | head -1))"
fi
exit $fails
