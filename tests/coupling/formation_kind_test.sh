#!/usr/bin/env bash
# The acceptance of kind `formation` (docs/formation.md), on a coarse grid (h = 10 cm, CFL 2,
# 9 line points: seconds per run), with the scenarios' default model:
#   1. one bird in `formation` is `ibis-fixed` bit for bit on the same domain (timeseries.csv
#      and line_points.csv byte-identical, the period means equal);
#   2. a leader with a follower two spans (2.5 m) behind differs from itself alone in the same
#      domain by less than 1 % of |F| in F_Z and F_X and 1 % of P (the follower's bound vortex
#      induces at most Gamma b / (4 pi d^2) = 0.012 m/s there: 0.6 % of C_Z; a fifth of
#      ibis-fixed's 5 % resolution tolerance);
#   3. a follower one span directly behind lifts more in spatial anti-phase than in spatial
#      phase, by more than 2 % of its lift alone (twice that upstream bound);
#   4. an unknown key of a [[formation.bird]] table, and a freed body, are bad input (exit 2,
#      naming the line and key).
# Usage: formation_kind_test.sh FLAPSIM_EXE
set -euo pipefail
exe=${1:?flapsim executable}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export OMP_WAIT_POLICY=passive
coarse=(--set resolution.h=0.1 --set resolution.cfl=2 --set resolution.line_points=9
        --set wake.periods=0.3 --set domain.half_width=1.1 --set domain.half_height=1.0
        --set output.vtk_every=0 --set output.field_every=0 --no-plots --quiet -j 1)
run() { "$exe" run "$@" > "$tmp/log" 2>&1 || { cat "$tmp/log"; exit 1; }; }

# 1. One bird.
run scenarios/ibis_fixed.toml "${coarse[@]}" --set time.periods=2 --set wake.cv_box=false \
    --set wake.frozen=false --set validation.refined_run=false --set output.checkpoint_every=0 \
    --out "$tmp/fixed"
run scenarios/formation.toml "${coarse[@]}" --set time.periods=2 --set 'formation.bird=[{}]' \
    --out "$tmp/one"
for f in timeseries.csv line_points.csv; do
  cmp -s "$tmp/fixed/$f" "$tmp/one/$f" || { echo "1: $f differs from ibis-fixed's"; exit 1; }
done

# 2. A follower far behind; 3. spatial phase against anti-phase directly behind.
run scenarios/formation.toml "${coarse[@]}" --set time.periods=3 \
    --set 'formation.bird=[{name = "leader"}, {name = "follower", dx = 2.5}]' --out "$tmp/far"
for ph in spatial spatial-anti; do
  run scenarios/formation.toml "${coarse[@]}" --set time.periods=3 --set formation.solo=false \
      --set "formation.bird=[{name = \"leader\"}, {name = \"follower\", dx = 1.25, phase = \"$ph\"}]" \
      --out "$tmp/$ph"
done
/usr/bin/python3 - "$tmp" <<'PY'
import json, math, sys
t = sys.argv[1]
res = lambda d: json.load(open(f"{t}/{d}/summary.json"))["results"]
a, b = res("fixed"), res("one")["formation"][0]["last_period"]
assert a["FZ_mean_N"] == b["FZ_N"] and a["FX_mean_N"] == b["FX_N"] and a["P_mean_W"] == b["P_W"], \
    f"1: period means differ: {a['FZ_mean_N']} vs {b['FZ_N']}"
lead = res("far")["formation"][0]
L, S = lead["last_period"], lead["solo_last_period"]
F = math.hypot(S["FX_N"], S["FZ_N"])
d = {"FZ": abs(L["FZ_N"] - S["FZ_N"]) / F, "FX": abs(L["FX_N"] - S["FX_N"]) / F,
     "P": abs(L["P_W"] - S["P_W"]) / S["P_W"]}
print("2: leader with a follower 2.5 m behind vs alone: " +
      ", ".join(f"{k} {v:.2%}" for k, v in d.items()))
assert max(d.values()) < 0.01, "2: the leader changes by more than 1 %"
lift = {ph: res(ph)["formation"][1]["last_period"]["lift_N"] for ph in ("spatial", "spatial-anti")}
alone = -S["FZ_N"]
print(f"3: follower 1.25 m behind: lift {lift['spatial']:.4g} N in spatial phase, "
      f"{lift['spatial-anti']:.4g} N in anti-phase (a lone bird {alone:.4g} N)")
assert lift["spatial-anti"] - lift["spatial"] > 0.02 * alone, "3: anti-phase does not lift more"
PY

# 4. Bad input.
printf 'kind = "formation"\n[[formation.bird]]\nname = "a"\ndX = 1\n' > "$tmp/bad.toml"
set +e
"$exe" check "$tmp/bad.toml" > "$tmp/bad.log" 2>&1
rc=$?
set -e
[[ $rc -eq 2 ]] || { echo "4: exit $rc, expected 2"; cat "$tmp/bad.log"; exit 1; }
grep -q "bad.toml:4" "$tmp/bad.log" && grep -q "unknown key 'dX'" "$tmp/bad.log" ||
  { echo "4: the message does not name the line and key"; cat "$tmp/bad.log"; exit 1; }
set +e
"$exe" check scenarios/formation.toml --set body.free_pitch=true > "$tmp/free.log" 2>&1
rc=$?
set -e
[[ $rc -eq 2 ]] && grep -q "body.free_pitch" "$tmp/free.log" ||
  { echo "4: a freed body: exit $rc, expected 2 naming the key"; cat "$tmp/free.log"; exit 1; }
echo "formation: all checks passed"
