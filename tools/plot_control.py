#!/usr/bin/python3
"""Figures of the fixed-body control kinds (`ibis-identify`, `ibis-equilibrium`; docs/control.md).

Usage: /usr/bin/python3 tools/plot_control.py OUTDIR

ibis-identify: reads OUTDIR/identify.csv (one row per run: the gait, F_Z, F_X, M_Y, C_Z, C_X,
C_M) and OUTDIR/S.json (S, R^2, the reference q, S, c-bar, weight and body drag), and writes
  plots/identify_fig9.png   C_Z, C_X, C_M against each of q0_sY, A_sY, A_sX, q0_sZ: the runs
                            (dots) and the least-squares lines of S (with R^2); C_W = W/(q S) is
                            marked on the C_Z row (as -C_W: Z is down) and C_D,body = D/(q S) on
                            the C_X row: the equilibrium's targets (cf. the paper's fig. 9)
ibis-equilibrium: reads OUTDIR/equilibrium.json and OUTDIR/equilibrium.csv, and writes
  plots/equilibrium_fig7.png     the three solved parameters and the power against A_sY, the
                                 minimum-power point marked (cf. fig. 7)
  plots/equilibrium_history.png  every period of the run: the gait (target) and the residuals of
                                 F_Z, F_X, M_Y with the tolerances; measured periods as dots
Debian python3-matplotlib (Agg).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PARAMS = ["q0_sY", "A_sY", "A_sX", "q0_sZ"]
LABELS = {"q0_sY": "$q_{0,sY}$ (deg)", "A_sY": "$A_{sY}$ (deg)", "A_sX": "$A_{sX}$ (deg)",
          "q0_sZ": "$q_{0,sZ}$ (deg)"}


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = {h: [] for h in header}
    for r in rows[1:]:
        if len(r) == len(header):
            for h, v in zip(header, r):
                data[h].append(float(v))
    return data


def plot_identify(out):
    d = read_csv(os.path.join(out, "identify.csv"))
    with open(os.path.join(out, "S.json")) as f:
        S = json.load(f)
    ref = S["reference"]
    qS = ref["q_Pa"] * ref["S_m2"]
    scale = [qS, qS, qS * ref["cbar_m"]]  # F_Z, F_X, M_Y -> C_Z, C_X, C_M
    cols = ["CZ", "CX", "CM"]
    names = ["$C_Z$", "$C_X$", "$C_M$"]
    fig, ax = plt.subplots(3, 4, figsize=(12, 8), sharey="row")
    for j, p in enumerate(PARAMS):
        rows = [i for i in range(len(d["run"])) if d["parameter"][i] in (-1, j)]
        x = [d[p + "_deg"][i] for i in rows]
        x0 = S["base_gait_deg"][j]
        for i in range(3):
            a = ax[i][j]
            a.plot(x, [d[cols[i]][k] for k in rows], "ko", ms=4, label="runs (period %d)" % S["period"])
            slope = S["S_per_deg"][i][j] / scale[i]
            # The fit passes through the sweep's mean; draw it over the sweep's range.
            ys = [d[cols[i]][k] for k in rows]
            xm, ym = sum(x) / len(x), sum(ys) / len(ys)
            lo, hi = min(x), max(x)
            a.plot([lo, hi], [ym + slope * (lo - xm), ym + slope * (hi - xm)], "b-",
                   label="fit, $R^2$ = %.3f" % S["r2"][i][j])
            if i == 0:
                a.axhline(-ref["weight_N"] / qS, color="#e0b000", label="$-C_W$ (weight)")
            if i == 1:
                a.axhline(ref["body_drag_N"] / qS, color="#e0b000", label="$C_{D,body}$")
            if i == 2:
                a.axhline(0, color="#e0b000", label="zero moment")
            a.axvline(x0, color="grey", lw=0.5)
            a.legend(fontsize=7, loc="best")
            if j == 0:
                a.set_ylabel(names[i])
            if i == 2:
                a.set_xlabel(LABELS[p])
    fig.suptitle("Ibis, body fixed: period-mean coefficients against the gait parameters "
                 "(cf. paper fig. 9; h = %g m)" % S["h_m"])
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "identify_fig9.png"), dpi=110)
    plt.close(fig)


def plot_equilibrium(out):
    with open(os.path.join(out, "equilibrium.json")) as f:
        E = json.load(f)
    pts = E["equilibria"]
    a_sy = [p["A_sY_deg"] for p in pts]
    ok = [p["converged"] for p in pts]
    fig, ax = plt.subplots(4, 1, figsize=(6, 9), sharex=True)
    for a, key, lab in zip(ax, ["q0_sY_deg", "A_sX_deg", "q0_sZ_deg", "P_W"],
                           ["$q_{0,sY}$ (deg)", "$A_{sX}$ (deg)", "$q_{0,sZ}$ (deg)", "power (W)"]):
        y = [p[key] for p in pts]
        a.plot(a_sy, y, "b-")
        a.plot([x for x, o in zip(a_sy, ok) if o], [v for v, o in zip(y, ok) if o], "bo",
               label="converged")
        if not all(ok):
            a.plot([x for x, o in zip(a_sy, ok) if not o], [v for v, o in zip(y, ok) if not o],
                   "rx", label="not converged")
        a.set_ylabel(lab)
        if "minimum_power" in E:
            a.axvline(E["minimum_power"]["A_sY_deg"], color="#e0b000", lw=1)
    if "minimum_power" in E:
        m = E["minimum_power"]
        ax[3].plot([m["A_sY_deg"]], [m["P_W"]], "*", color="#e0b000", ms=12,
                   label="minimum power %.1f W" % m["P_W"])
    ax[3].legend(fontsize=8)
    ax[-1].set_xlabel("$A_{sY}$ (deg)")
    fig.suptitle("Ibis, body fixed: equilibrium gaits and power\n(cf. paper fig. 7; h = %g m)"
                 % E["h_m"], fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "equilibrium_fig7.png"), dpi=110)
    plt.close(fig)

    d = read_csv(os.path.join(out, "equilibrium.csv"))
    n = d["period"]
    meas = [i for i in range(len(n)) if d["measured"][i] > 0]
    fig, ax = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for p in PARAMS:
        ax[0].plot(n, d[p + "_deg"], "-", label=p)
    ax[0].set_ylabel("gait target (deg)")
    ax[0].legend(fontsize=7, ncol=4)
    tolF = 0.01 * E["weight_N"]
    for a, key, lab, tol in zip(ax[1:], ["res_FZ_N", "res_FX_N", "res_MY_Nm"],
                                ["$F_Z + W$ (N)", "$F_X - D_{body}$ (N)", "$M_Y$ (N m)"],
                                [tolF, tolF, 0.01]):
        a.plot(n, d[key], "-", color="0.6")
        a.plot([n[i] for i in meas], [d[key][i] for i in meas], "bo", ms=3, label="measured")
        a.axhspan(-tol, tol, color="#e0b000", alpha=0.3, label="tolerance")
        a.set_ylabel(lab)
        a.set_yscale("symlog", linthresh=tol)
        a.legend(fontsize=7)
    ax[-1].set_xlabel("period")
    fig.suptitle("Equilibrium controller: gait and residuals, period by period")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "equilibrium_history.png"), dpi=110)
    plt.close(fig)


def main():
    out = sys.argv[1]
    os.makedirs(os.path.join(out, "plots"), exist_ok=True)
    if os.path.exists(os.path.join(out, "identify.csv")):
        plot_identify(out)
    if os.path.exists(os.path.join(out, "equilibrium.json")):
        plot_equilibrium(out)


if __name__ == "__main__":
    main()
