#!/usr/bin/python3
"""Figures of the free-flight kinds (`ibis-trim`, `ibis-speed-step`; docs/control.md).

Usage: /usr/bin/python3 tools/plot_flight.py OUTDIR

Reads OUTDIR/timeseries.csv (every step: t_s, vx_cg_m_s, vz_cg_m_s, pitch_deg, x_cg_m, z_cg_m,
t_over_T) and OUTDIR/flight.csv (every period: the gait target flown, the period means of the
state, the references, free = 1 once the body flies), and writes into OUTDIR/plots/:
  flight_state.png       v_Z, v_X and the pitch against time: instantaneous (blue), period
                         means (red), the references (black); the release shaded (cf. fig. 16a)
  flight_gait.png        the four gait parameters q0_sY, A_sY, A_sX, q0_sZ against time
                         (cf. fig. 16b)
  flight_trajectory.png  the last period: the CG minus its mean motion (X, Z; up = -Z) with the
                         body's pitch drawn as short lines (cf. fig. 15a), and X, Z and pitch
                         against t/T (fig. 15b)
Frame D: X forward, Z down (v_Z > 0: sinking); pitch nose up > 0. Debian python3-matplotlib.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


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


def release_time(fl):
    """End of the last held period (s), or None."""
    held = [t for t, f in zip(fl["t_end_s"], fl["free"]) if f < 0.5]
    return held[-1] if held else None


def plot_state(out, ts, fl):
    fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    t_rel = release_time(fl)
    # The period mean of a period is drawn at the period's end (what the loops read there).
    rows = [("vz_cg_m_s", "vZ_m_s", "ref_vZ_m_s", "$v_Z$ (m/s, down > 0)"),
            ("vx_cg_m_s", "vX_m_s", "ref_vX_m_s", "$v_X$ (m/s)"),
            ("pitch_deg", "theta_deg", "ref_theta_deg", "pitch $\\theta$ (deg)")]
    for a, (k_inst, k_mean, k_ref, lab) in zip(ax, rows):
        a.plot(ts["t_s"], ts[k_inst], "b-", lw=0.6, label="instantaneous")
        a.plot(fl["t_end_s"], fl[k_mean], "r.-", label="period mean (eq. 7)")
        a.step(fl["t_end_s"], fl[k_ref], "k-", where="post", lw=1.0, label="reference")
        if t_rel is not None:
            a.axvspan(0, t_rel, color="0.9", zorder=0)
        a.set_ylabel(lab)
        a.legend(loc="best", fontsize=7)
    ax[-1].set_xlabel("t (s); shaded: body held")
    fig.suptitle("Free flight: the state and its references (cf. paper fig. 16a)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "flight_state.png"), dpi=120)
    plt.close(fig)


def plot_gait(out, fl):
    fig, ax = plt.subplots(4, 1, figsize=(8, 8), sharex=True)
    t_rel = release_time(fl)
    labels = {"q0_sY_deg": "$q_{0,sY}$", "A_sY_deg": "$A_{sY}$", "A_sX_deg": "$A_{sX}$",
              "q0_sZ_deg": "$q_{0,sZ}$"}
    # The target flown over a period is the one set at its start: drawn as a step from the start.
    t_start = [t - (fl["t_end_s"][0]) for t in fl["t_end_s"]]
    for a, (k, lab) in zip(ax, labels.items()):
        a.step(t_start, fl[k], "b-", where="post")
        if t_rel is not None:
            a.axvspan(0, t_rel, color="0.9", zorder=0)
        a.set_ylabel(lab + " (deg)")
    ax[-1].set_xlabel("t (s); shaded: body held")
    fig.suptitle("Free flight: the gait parameters set by the controllers (cf. paper fig. 16b)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "flight_gait.png"), dpi=120)
    plt.close(fig)


def plot_trajectory(out, ts):
    t = ts["t_over_T"]
    if not t:
        return
    n_per = math.floor(t[-1] + 1e-9)
    idx = [i for i, x in enumerate(t) if x >= n_per - 1e-9] if n_per >= 1 else list(range(len(t)))
    if len(idx) < 3:
        return
    i0, i1 = idx[0], idx[-1]
    dt = ts["t_s"][i1] - ts["t_s"][i0]
    vx = (ts["x_cg_m"][i1] - ts["x_cg_m"][i0]) / dt if dt > 0 else 0.0
    vz = (ts["z_cg_m"][i1] - ts["z_cg_m"][i0]) / dt if dt > 0 else 0.0
    X = [100 * (ts["x_cg_m"][i] - ts["x_cg_m"][i0] - vx * (ts["t_s"][i] - ts["t_s"][i0])) for i in idx]
    Z = [100 * (ts["z_cg_m"][i] - ts["z_cg_m"][i0] - vz * (ts["t_s"][i] - ts["t_s"][i0])) for i in idx]
    th = [ts["pitch_deg"][i] for i in idx]
    ph = [t[i] - n_per for i in idx]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    ax[0].plot(X, [-z for z in Z], "b-")
    span = max(max(X) - min(X), max(Z) - min(Z), 1e-3)
    L = 0.15 * span
    for k in range(0, len(idx), max(1, len(idx) // 16)):
        a = math.radians(th[k])
        ax[0].plot([X[k] - L * math.cos(a), X[k] + L * math.cos(a)],
                   [-Z[k] - L * math.sin(a), -Z[k] + L * math.sin(a)], "r-", lw=1.0)
    ax[0].set_aspect("equal", adjustable="datalim")
    ax[0].set_xlabel("X - mean motion (cm, forward >)")
    ax[0].set_ylabel("height - mean motion (cm)")
    ax[0].set_title("CG over the last period (red: body pitch; cf. fig. 15a)")
    ax[1].plot(ph, X, "b-", label="X (cm)")
    ax[1].plot(ph, [-z for z in Z], "g-", label="height (cm)")
    a2 = ax[1].twinx()
    a2.plot(ph, th, "r-", label="pitch (deg)")
    a2.set_ylabel("pitch (deg)")
    ax[1].set_xlabel("t/T in the last period")
    ax[1].set_ylabel("cm")
    ax[1].legend(loc="upper left", fontsize=7)
    a2.legend(loc="upper right", fontsize=7)
    ax[1].set_title("position and pitch (cf. fig. 15b)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "flight_trajectory.png"), dpi=120)
    plt.close(fig)


def main():
    out = sys.argv[1]
    os.makedirs(os.path.join(out, "plots"), exist_ok=True)
    ts_path, fl_path = os.path.join(out, "timeseries.csv"), os.path.join(out, "flight.csv")
    if not (os.path.exists(ts_path) and os.path.exists(fl_path)):
        return
    ts, fl = read_csv(ts_path), read_csv(fl_path)
    if not fl["period"]:
        return
    plot_state(out, ts, fl)
    plot_gait(out, fl)
    plot_trajectory(out, ts)


if __name__ == "__main__":
    main()
