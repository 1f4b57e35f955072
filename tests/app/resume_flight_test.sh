#!/usr/bin/env bash
# Checkpoint and resume of the free-flight kinds (cases/flight.hpp): the loops' state between
# steps (integrators, the running and period means, the gait target and its blend, the soft
# release, the body held or free) is in each checkpoint. A coarse, short ibis-trim killed with
# SIGKILL at a random moment after its first checkpoint, and stopped by SIGTERM in mid-period,
# and a two-flight power-table killed at a random moment after the first flight's first
# checkpoint and stopped in its second flight (the first then comes from
# checkpoint_power_table.bin), resumed with `flapsim run --resume`, end
# with flight.csv, timeseries.csv, the other outputs and the numbers of summary.json
# bit-identical to the runs that were not stopped (same thread count).
# Usage: resume_flight_test.sh FLAPSIM_EXE
set -euo pipefail
exe=${1:?flapsim executable}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export OMP_WAIT_POLICY=passive
source "$(dirname "$0")/resume_lib.sh"

# The coarse grid of the flight tests (tests/validation/control.cmake): 2 periods held, then
# free in X and Z; periods of 20 steps, a checkpoint after each.
coarse=(--set resolution.h=0.1 --set resolution.line_points=9 --set domain.half_width=1.1
        --set domain.half_height=1.0 --set control.hold_periods=2 --set wake.periods=1
        --no-plots --quiet -j 1)
run() {  # run SCENARIO OUT ARGS...: in the background, its process in $pid
  local sc=$1 out=$2
  shift 2
  "$exe" run "$sc" "${coarse[@]}" "$@" --out "$out" > "$out.log" 2>&1 & pid=$!
}
reference() {  # reference SCENARIO OUT ARGS...: the run that is not stopped
  run "$@"
  wait "$pid" || { cat "$2.log"; exit 1; }
}

# 1. ibis-trim: 2 periods held (the hold's trim corrections), 2 free (the period loops, the
#    soft release), the wake fields at 2 phases of the last period (~5 s).
trim=(--set trim.free_periods=2 --set output.field_phases=2)
files=(flight.csv timeseries.csv line_points.csv wake_top.csv wake_side.csv
       wing_snapshots.json fields/lines.pvd fields/wake.pvd fields/wake_final.pvd)
reference scenarios/ibis_trim.toml "$tmp/trim" "${trim[@]}"
out="$tmp/trim_kill"
run scenarios/ibis_trim.toml "$out" "${trim[@]}"
wait_file "$out" "$pid" checkpoint.bin
sleep "$((RANDOM % 3)).$((RANDOM % 10))"
stop_kill "$pid"
rows=$(($(wc -l < "$out/timeseries.csv") - 1))
resume "$out"
compare "$out" "$tmp/trim" "${files[@]}"
echo "ibis-trim: kill -9 after $rows steps, resumed: outputs and summary bit-identical: ok"

out="$tmp/trim_term"
run scenarios/ibis_trim.toml "$out" "${trim[@]}"
wait_file "$out" "$pid" flight.csv
while (($(wc -l < "$out/flight.csv") < 3)); do  # the hold's 2 rows: in the first free period
  kill -0 "$pid" 2> /dev/null || { echo "ibis-trim ended before its release"; exit 1; }
  sleep 0.05
done
stop_term "$out" "$pid"
resume "$out"
compare "$out" "$tmp/trim" "${files[@]}"
echo "ibis-trim: SIGTERM after the release, resumed from the step reached: bit-identical: ok"

# 2. power-table: two flights (14 and 16 m/s) of 2 held and 2 free periods, the loops updated
#    at every step on the running mean (~9 s).
table=(--set power.free_periods=2 --set power.check_periods=1 --set power.speeds=[14,16]
       --set power.stall=separation-lag --set control.update=step)
files=(flight_lag_14ms.csv flight_lag_16ms.csv timeseries_lag_14ms.csv timeseries_lag_16ms.csv
       power_table.csv power_table.md)
reference scenarios/power_table.toml "$tmp/table" "${table[@]}"
out="$tmp/table_kill"
run scenarios/power_table.toml "$out" "${table[@]}"
wait_file "$out" "$pid" checkpoint_timeseries_lag_14ms.bin
sleep "$((RANDOM % 2)).$((RANDOM % 10))"
stop_kill "$pid"
[[ -f "$out/checkpoint_power_table.bin" ]] && where="second" || where="first"
resume "$out"
compare "$out" "$tmp/table" "${files[@]}"
echo "power-table: kill -9 in the $where flight, resumed: outputs and summary bit-identical: ok"

out="$tmp/table_term"
run scenarios/power_table.toml "$out" "${table[@]}"
wait_file "$out" "$pid" checkpoint_timeseries_lag_16ms.bin
stop_term "$out" "$pid"
[[ -f "$out/checkpoint_power_table.bin" && ! -f "$out/checkpoint_timeseries_lag_14ms.bin" ]] ||
  { echo "power-table: the first flight is not in the table's checkpoint"; exit 1; }
resume "$out"
compare "$out" "$tmp/table" "${files[@]}"
echo "power-table: SIGTERM in the second flight, resumed: bit-identical: ok"
