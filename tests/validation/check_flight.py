#!/usr/bin/python3
"""Mechanics checks of a short free-flight run (ibis-trim, ibis-speed-step, power-table on a
coarse grid; tests/validation/control.cmake). Not the physics (that is the full cases'): that
the run finished, flew the periods it was asked for, held and then freed the body, and that
the loops acted.

Usage: check_flight.py OUTDIR KIND HOLD FREE FREED [V_START]
  FREED: control.free of the run (x-z-pitch, x-z or pitch)
Exits 1 with a message naming what failed.
"""
import csv
import json
import os
import sys


def fail(msg):
    print("check_flight: " + msg)
    sys.exit(1)


def rows(path):
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def check_flight_csv(path, hold, free, freed, v_start=None):
    r = rows(path)
    if len(r) != hold + free:
        fail("%s: %d periods, expected %d" % (path, len(r), hold + free))
    held = [x for x in r if x["free"] < 0.5]
    flown = [x for x in r if x["free"] > 0.5]
    if len(held) != hold or len(flown) != free:
        fail("%s: %d held and %d free periods, expected %d and %d"
             % (path, len(held), len(flown), hold, free))
    # Held: the pitch is locked (exactly 0), and X flies straight at v_start if prescribed
    # (the whole bird's CG: the wings' periodic motion adds nothing over a period; a gait
    # correction of the hold shifts it by < 0.01 m/s).
    for x in held:
        if x["theta_deg"] != 0.0 or x["pitch_min_deg"] != 0.0 or x["pitch_max_deg"] != 0.0:
            fail("%s: period %d is held but the pitch moved" % (path, x["period"]))
        if v_start is not None and x["period"] > 1 and abs(x["vX_m_s"] - v_start) > 0.01:
            fail("%s: period %d held at v_X = %g, prescribed %g"
                 % (path, x["period"], x["vX_m_s"], v_start))
    # The release keeps the speed: the first free period's mean v_X stays near v_start (the
    # loops and the soft release act on departures from it; 0.1 m/s is ten times the change
    # the loops make in one period at the coarse grid).
    if v_start is not None and abs(flown[0]["vX_m_s"] - v_start) > 0.1:
        fail("%s: the first free period flew at v_X = %g, released at %g"
             % (path, flown[0]["vX_m_s"], v_start))
    # Free: the body moves as freed, and the loops change the gait after the first free period.
    pitched = any(x["pitch_max_deg"] != x["pitch_min_deg"] for x in flown)
    if pitched != ("pitch" in freed):
        fail("%s: the pitch %s after the release (control.free = %s)"
             % (path, "moved" if pitched else "never moved", freed))
    if "x-z" in freed and not any(abs(x["vZ_m_s"]) > 0 for x in flown):
        fail("%s: the CG never moved vertically after the release" % path)
    g0 = [held[-1][k] for k in ("q0_sY_deg", "A_sX_deg", "q0_sZ_deg")]
    if free >= 2 and all([flown[-1][k] for k in ("q0_sY_deg", "A_sX_deg", "q0_sZ_deg")][i] == g0[i]
                         for i in range(3)):
        fail("%s: the loops never changed the gait" % path)
    return r


def main():
    out, kind, hold, free = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
    freed = sys.argv[5]
    v_start = float(sys.argv[6]) if len(sys.argv) > 6 else None
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    if s.get("status") != "ok":
        fail("summary status %r: %s" % (s.get("status"), s.get("reason", "")))
    if kind == "power-table":
        table = rows(os.path.join(out, "power_table.csv"))
        if not table or not os.path.getsize(os.path.join(out, "power_table.md")):
            fail("no power table")
        for name in sorted(os.listdir(out)):
            if name.startswith("flight_") and name.endswith(".csv"):
                check_flight_csv(os.path.join(out, name), hold, free, freed)
        if any(x["P_W"] <= 0 for x in table):
            fail("a non-positive power in the table")
    else:
        r = check_flight_csv(os.path.join(out, "flight.csv"), hold, free, freed, v_start)
        if kind == "ibis-speed-step":
            refs = [x["ref_vX_m_s"] for x in r]
            if not (refs[0] < refs[-1]):
                fail("the reference v_X did not step up: %s" % refs)
    print("check_flight: ok")


if __name__ == "__main__":
    main()
