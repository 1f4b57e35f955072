#!/usr/bin/python3
"""Figures of a bird gait run (scenario kind `ibis-gait`), analogues of the paper's figs. 4 and 6.

Usage: /usr/bin/python3 tools/plot_bird.py OUTDIR

Reads OUTDIR/timeseries.csv (columns tip_[xyz]_m, wrist_[xyz]_m relative to the right shoulder,
q_*_deg, tau_*_Nm, P_W, Pbar_W) and OUTDIR/wing_snapshots.json (right-wing bones and feathers over
the last period), and writes into OUTDIR/plots/:
  bird_trajectories.png  wingtip and wrist paths over the last period: top, side and rear views
                         (fig. 6; frame I: X forward, Y right wing, Z down, drawn with up = -Z)
  bird_snapshots.png     the right wing (bones, feathers, leading and trailing edges) at evenly
                         spaced times of the last period (fig. 4)
  bird_torques_power.png joint angles, joint torques and mechanical power over the last period
Uses Debian's python3-matplotlib (Agg backend).
"""
import csv
import json
import os
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

JOINTS = ["sY", "sX", "sZ", "eZ", "wY", "wZ"]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = {h: [] for h in header}
    for r in rows[1:]:
        if len(r) != len(header):
            continue
        for h, v in zip(header, r):
            data[h].append(float(v))
    return data


def last_period(data, period):
    t = data["t_s"]
    t0 = t[-1] - period
    idx = [i for i, ti in enumerate(t) if ti >= t0 - 1e-12]
    return {k: [v[i] for i in idx] for k, v in data.items()}


def trajectories(d, out):
    fig, axes = plt.subplots(1, 3, figsize=(15, 5))
    views = [("top view", "y", "x", 1, 1, "Y (span) [m]", "X (forward) [m]"),
             ("side view", "x", "z", 1, -1, "X (forward) [m]", "-Z (up) [m]"),
             ("rear view", "y", "z", 1, -1, "Y (span) [m]", "-Z (up) [m]")]
    for ax, (title, h, v, sh, sv, xl, yl) in zip(axes, views):
        for pt, style in (("tip", "b-"), ("wrist", "r-")):
            xs = [sh * a for a in d[f"{pt}_{h}_m"]]
            ys = [sv * a for a in d[f"{pt}_{v}_m"]]
            ax.plot(xs, ys, style, lw=1.5, label="wingtip" if pt == "tip" else "wrist")
            ax.plot(xs[0], ys[0], style[0] + "o", ms=5)  # t = start of the period
        ax.plot(0, 0, "k+", ms=10, label="shoulder")
        ax.set_title(title)
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best")
    fig.suptitle("Wingtip and wrist trajectories over one period, relative to the shoulder "
                 "(dot: mid-downstroke)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "bird_trajectories.png"), dpi=110)
    plt.close(fig)


def snapshots(js, out):
    snaps = js["snapshots"]
    if not snaps:
        return
    n = len(snaps)
    ncol = min(n, 4)
    nrow = (n + ncol - 1) // ncol
    fig = plt.figure(figsize=(4.2 * ncol, 4.0 * nrow))
    # common limits
    pts = []
    for s in snaps:
        pts += s["bones"] + s["feather_tips"] + s["feather_roots"]
    lo = [min(p[i] for p in pts) for i in range(3)]
    hi = [max(p[i] for p in pts) for i in range(3)]
    span = max(h - l for h, l in zip(hi, lo))
    mid = [(h + l) / 2 for h, l in zip(hi, lo)]
    for k, s in enumerate(snaps):
        ax = fig.add_subplot(nrow, ncol, k + 1, projection="3d")
        bones = s["bones"]
        # plotted axes: X forward, Y span, up = -Z
        ax.plot([p[0] for p in bones], [p[1] for p in bones], [-p[2] for p in bones], "b-",
                lw=2.5)
        roots, tips = s["feather_roots"], s["feather_tips"]
        for r, t in zip(roots, tips):
            ax.plot([r[0], t[0]], [r[1], t[1]], [-r[2], -t[2]], "b-", lw=1)
        if tips:
            te = list(reversed(tips))  # s4 ... p3: trailing edge
            ax.plot([p[0] for p in te], [p[1] for p in te], [-p[2] for p in te], "g-", lw=1.2)
            le = [bones[0], bones[2], bones[3], tips[0]]  # shoulder, wrist, hand tip, p3 tip
            ax.plot([p[0] for p in le], [p[1] for p in le], [-p[2] for p in le], "g-", lw=1.2)
        ax.set_xlim(mid[0] - span / 2, mid[0] + span / 2)
        ax.set_ylim(mid[1] - span / 2, mid[1] + span / 2)
        ax.set_zlim(-mid[2] - span / 2, -mid[2] + span / 2)
        ax.view_init(elev=25, azim=150)  # from above, behind and outboard of the right wing
        ax.set_title(f"t = {s['t']:.4f} s", fontsize=10)
        ax.set_xlabel("X")
        ax.set_ylabel("Y")
        ax.set_zlabel("-Z")
        ax.tick_params(labelsize=6)
    fig.suptitle("Right wing over one period: bones and control-feathers (blue), leading and "
                 "trailing edges (green)")
    fig.subplots_adjust(left=0.02, right=0.98, bottom=0.03, top=0.9, wspace=0.05, hspace=0.1)
    fig.savefig(os.path.join(out, "bird_snapshots.png"), dpi=100)
    plt.close(fig)


def torques_power(d, out):
    fig, axes = plt.subplots(3, 1, figsize=(9, 10), sharex=True)
    t = d["t_s"]
    for j in JOINTS:
        axes[0].plot(t, d[f"q_{j}_deg"], label=j)
        axes[1].plot(t, d[f"tau_{j}_Nm"], label=j)
    axes[0].set_ylabel("joint angle [deg]")
    axes[1].set_ylabel("joint torque, right wing [N m]")
    axes[2].plot(t, d["P_W"], "k-", label="P (both wings)")
    if "P_diss_W" in d:
        axes[2].plot(t, d["P_diss_W"], "g--", label="feather dissipation")
    axes[2].set_ylabel("mechanical power [W]")
    axes[2].set_xlabel("t [s]")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=8, ncol=3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "bird_torques_power.png"), dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    outdir = sys.argv[1]
    with open(os.path.join(outdir, "scenario.resolved.toml"), "rb") as f:
        sc = tomllib.load(f)
    period = 1.0 / sc["gait"]["f"]
    plots = os.path.join(outdir, "plots")
    os.makedirs(plots, exist_ok=True)
    d = last_period(read_csv(os.path.join(outdir, "timeseries.csv")), period)
    trajectories(d, plots)
    torques_power(d, plots)
    snap_path = os.path.join(outdir, "wing_snapshots.json")
    if os.path.exists(snap_path):
        with open(snap_path) as f:
            snapshots(json.load(f), plots)
    return 0


if __name__ == "__main__":
    sys.exit(main())
