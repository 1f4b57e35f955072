#!/usr/bin/env bash
# Checkpoint and resume (coupling::CoupledRun, io/checkpoint.hpp): a run killed with SIGKILL at
# a random moment after its first checkpoint, and one stopped by SIGTERM in mid-period, resumed
# with `flapsim run --resume`, end with timeseries.csv, the other outputs and the numbers of
# summary.json bit-identical to a run that was not stopped (same thread count). A damaged
# checkpoint, one of another flapsim version or another scenario, and a kind without
# checkpoints are refused with exit 2, the folder left as it was. A new run into a folder
# removes the folder's old checkpoints.
# Usage: resume_test.sh FLAPSIM_EXE
set -euo pipefail
exe=${1:?flapsim executable}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export OMP_WAIT_POLICY=passive

# A short coupled run on a coarse grid with every diagnostic on (control volume, frozen wake,
# VTK): 3 periods of 54 steps, a checkpoint after each period. The control-volume box is made
# smaller so that it fits the coarse grid's domain.
args=(--set resolution.h=0.07 --set time.periods=3 --set wake.cv_half_width=0.6
      --set wake.cv_half_height=0.5 --no-plots --quiet -j 1)
start() { "$exe" run scenarios/default.toml "${args[@]}" --out "$1" > "$1.log" 2>&1 & pid=$!; }

"$exe" run scenarios/default.toml "${args[@]}" --out "$tmp/ref" > "$tmp/ref.log" 2>&1 ||
  { cat "$tmp/ref.log"; exit 1; }

source "$(dirname "$0")/resume_lib.sh"
files=(timeseries.csv line_points.csv wake_top.csv wake_side.csv wing_snapshots.json
       fields/lines.pvd fields/wake.pvd fields/wake_final.pvd)

# 1. SIGKILL at a random moment after the first checkpoint (the run takes ~7 s; the first
#    checkpoint comes after ~2 s), then --resume.
out="$tmp/kill"
start "$out"
wait_file "$out" "$pid" checkpoint.bin
sleep "0.$((RANDOM % 10))$((RANDOM % 10))"
stop_kill "$pid"
rows=$(wc -l < "$out/timeseries.csv")
resume "$out"
compare "$out" "$tmp/ref" "${files[@]}"
echo "kill -9 after $((rows - 1)) rows, resumed: outputs and summary bit-identical: ok"

# 2. SIGTERM in mid-period: a checkpoint of the step reached, exit 143, then --resume.
out="$tmp/term"
start "$out"
wait_file "$out" "$pid" checkpoint.bin
sleep 0.5
stop_term "$out" "$pid"
resume "$out"
compare "$out" "$tmp/ref" "${files[@]}"
echo "SIGTERM, resumed from the step reached: bit-identical: ok"

refused() {  # --resume $1 must exit 2 with a message matching $2, leaving summary.json alone
  local before after rc
  before=$(md5sum < "$1/summary.json")
  set +e; "$exe" run --resume "$1" --no-plots --quiet -j 1 > "$1.refused.log" 2>&1; rc=$?; set -e
  [[ $rc -eq 2 ]] || { echo "$3: exit $rc, expected 2"; cat "$1.refused.log"; exit 1; }
  grep -q "$2" "$1.refused.log" || { echo "$3: no '$2' in:"; cat "$1.refused.log"; exit 1; }
  after=$(md5sum < "$1/summary.json")
  [[ "$before" == "$after" ]] || { echo "$3: summary.json changed"; exit 1; }
  echo "$3: refused with exit 2: ok"
}

# 3. A damaged checkpoint: one byte in the middle changed.
cp -r "$tmp/ref" "$tmp/bad"
/usr/bin/python3 - "$tmp/bad/checkpoint.bin" <<'PY'
import sys
p = sys.argv[1]
b = bytearray(open(p, "rb").read())
b[len(b) // 2] ^= 0x5A
open(p, "wb").write(b)
PY
refused "$tmp/bad" "checksum" "damaged checkpoint"

# 4. Another flapsim version: the program name in the header changed, the checksum made right.
cp -r "$tmp/ref" "$tmp/version"
/usr/bin/python3 - "$tmp/version/checkpoint.bin" <<'PY'
import struct, sys, zlib
p = sys.argv[1]
b = open(p, "rb").read()[:-4]
n = struct.unpack_from("<I", b, 20)[0]  # magic (8), format (4), size (8), program
name = b"flapsim 0.0.0"
b = b[:20] + struct.pack("<I", len(name)) + name + b[24 + n:]
b = b[:12] + struct.pack("<Q", len(b) + 4) + b[20:]
open(p, "wb").write(b + struct.pack("<I", zlib.crc32(b)))
PY
refused "$tmp/version" "written by flapsim 0.0.0" "checkpoint of another version"

# 5. Another scenario: a value of the folder's resolved scenario changed.
cp -r "$tmp/ref" "$tmp/other"
sed -i 's/^f = 4.0/f = 4.5/' "$tmp/other/scenario.resolved.toml"
grep -q '^f = 4.5' "$tmp/other/scenario.resolved.toml" || { echo "gait.f not found"; exit 1; }
refused "$tmp/other" "another scenario" "checkpoint of another scenario"

# 6. A kind that writes no checkpoints.
mkdir -p "$tmp/ring"
"$exe" describe vortex-ring > "$tmp/ring/scenario.resolved.toml"
echo '{}' > "$tmp/ring/summary.json"
refused "$tmp/ring" "writes no checkpoints" "kind without checkpoints"

# 7. A new run into a folder with an earlier run's checkpoints removes them first.
mkdir -p "$tmp/new"
touch "$tmp/new/checkpoint.bin" "$tmp/new/checkpoint_timeseries_x.bin"
"$exe" run scenarios/validation/multibody-analytic.toml --no-plots --quiet -j 1 --out "$tmp/new" \
  > "$tmp/new.log" 2>&1 || { cat "$tmp/new.log"; exit 1; }
ls "$tmp/new"/checkpoint*.bin > /dev/null 2>&1 && { echo "old checkpoints left"; exit 1; }
echo "a new run removed the folder's old checkpoints: ok"
