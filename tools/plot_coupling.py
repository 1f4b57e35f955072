#!/usr/bin/python3
"""Figures of a coupled run (scenario kinds `ibis-fixed`, `ibis-trim`), analogues of the paper's figs. 14 and 4.

Usage: /usr/bin/python3 tools/plot_coupling.py OUTDIR

Reads OUTDIR/timeseries.csv (t_over_T, FX_N, FZ_N, MY_cog_Nm, P_W, ...) and
OUTDIR/wing_snapshots.json (right wing over the last period: bones, feathers, lifting line and
its sections), OUTDIR/summary.json (weight, body drag), and writes into OUTDIR/plots/:
  coupling_forces.png  forces over the last period as in fig. 14: the lifting lines' (blue), the
                       control-volume force of eq. 17 measured in the wake (red; columns
                       FX_cv_N, FZ_cv_N when wake.cv_box is on) and the lines' force without
                       its profile drag (blue dotted: what the wake can show), the target
                       forces (yellow: weight, body drag); lift -F_Z, thrust F_X, M_Y about
                       the CoG (lines only), power; t/T = 0 is mid-downstroke, downstroke shaded
  coupling_wing.png    the right wing with its lifting line and sections at evenly spaced times
                       of the last period, top and rear views (cf. fig. 4)
  coupling_alpha.png   angle of attack along the span at mid-down/upstroke (line_points.csv)
  coupling_frozen_wake.png  the frozen wake (snapshots of the near-wake slab laid side by side)
                       against the computed wake at the end of the run, largest |omega| along
                       Z (top view) and along Y (side view), from wake_top.csv and
                       wake_side.csv (wake.frozen; cf. fig. 12)
If OUTDIR/timeseries_refined.csv exists (`flapsim validate ibis-fixed`: the h / 1.5 run), its
last period is drawn dashed in coupling_forces.png (lines and control volume).
Frame I: X forward, Y right wing, Z down (drawn with up = -Z). Debian python3-matplotlib (Agg).
"""
import csv
import json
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
        if len(r) != len(header):
            continue
        for h, v in zip(header, r):
            data[h].append(float(v))
    return data


def last_period(d):
    t = d["t_over_T"]
    if not t:
        return []
    n_per = math.floor(t[-1] + 1e-9)
    return [i for i, x in enumerate(t) if x >= n_per - 1e-9] if n_per >= 1 else list(range(len(t)))


def headline(out):
    try:
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
    except (OSError, ValueError):
        return {}
    for key in ("headline", "results"):
        if key in s and isinstance(s[key], dict):
            return s[key]
    return s


def plot_forces(out, d, fine=None):
    idx = last_period(d)
    if not idx:
        return
    t0 = math.floor(d["t_over_T"][idx[0]] + 1e-9)
    ph = [d["t_over_T"][i] - t0 for i in idx]
    fidx, fph = [], []
    if fine:
        fidx = last_period(fine)
        if fidx:
            f0 = math.floor(fine["t_over_T"][fidx[0]] + 1e-9)
            fph = [fine["t_over_T"][i] - f0 for i in fidx]
    h = headline(out)
    weight = h.get("weight_N", 11.77)
    drag = h.get("body_drag_N", 0.369)
    fig, ax = plt.subplots(4, 1, figsize=(7, 9), sharex=True)
    series = [
        ([-d["FZ_N"][i] for i in idx], "lift $-F_Z$ (N)", weight, "weight"),
        ([d["FX_N"][i] for i in idx], "thrust $F_X$ (N)", drag, "body drag"),
        ([d["MY_cog_Nm"][i] for i in idx], "$M_Y$ about CoG (N m)", None, None),
        ([d["P_W"][i] for i in idx], "power both wings (W)", None, None),
    ]
    keys = [("FZ_N", -1.0), ("FX_N", 1.0), ("MY_cog_Nm", 1.0), ("P_W", 1.0)]
    cv_key = {"FZ_N": ("FZ_cv_N", "FZ_profile_N"), "FX_N": ("FX_cv_N", "FX_profile_N")}
    for a, (y, lab, ref, reflab), (key, sgn) in zip(ax, series, keys):
        a.plot(ph, y, "b-", label="lifting line, h" if fidx else "lifting line")
        if fidx:
            a.plot(fph, [sgn * fine[key][i] for i in fidx], "b--", lw=1.0,
                   label="lifting line, h / 1.5")
        if key in cv_key and cv_key[key][0] in d:
            ck, pk = cv_key[key]
            a.plot(ph, [sgn * d[ck][i] for i in idx], "r-",
                   label="control volume (eq. 17), h" if fidx else "control volume (eq. 17)")
            a.plot(ph, [sgn * (d[key][i] - d[pk][i]) for i in idx], "b:", lw=1.0,
                   label="lifting line minus its profile drag")
            if fidx and ck in fine:
                a.plot(fph, [sgn * fine[ck][i] for i in fidx], "r--", lw=1.0,
                       label="control volume, h / 1.5")
        if key == "P_W" and "P_aero_W" in d:
            a.plot(ph, [d["P_aero_W"][i] for i in idx], "g:", lw=1.0,
                   label="work on the air $-\\sum F_k \\cdot v_k$, h")
        if ref is not None:
            a.axhline(ref, color="#e0b000", ls="-", lw=1.2, label=reflab + " (target)")
        a.axhline(0, color="grey", lw=0.5)
        for lo, hi in ((0.0, 0.25), (0.75, 1.0)):
            a.axvspan(lo, hi, color="0.9", zorder=0)
        a.set_ylabel(lab)
        a.legend(loc="upper right", fontsize=7)
    ax[-1].set_xlabel("t/T in the last period (0 = mid-downstroke; shaded: downstroke)")
    fig.suptitle("Ibis: forces over the last period, lifting line vs wake (cf. paper fig. 14)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "coupling_forces.png"), dpi=120)
    plt.close(fig)


def plot_wing(out):
    path = os.path.join(out, "wing_snapshots.json")
    if not os.path.exists(path):
        return
    with open(path) as f:
        snaps = json.load(f)["snapshots"]
    if not snaps:
        return
    n = len(snaps)
    fig, ax = plt.subplots(2, n, figsize=(2.2 * n, 5), squeeze=False)
    for j, s in enumerate(snaps):
        for row, (u, v, ul, vl) in enumerate(((1, 0, "Y (m)", "X (m)"), (1, 2, "Y (m)", "-Z (m)"))):
            a = ax[row][j]
            sg = -1 if v == 2 else 1

            def P(p):
                return p[u], sg * p[v]

            b = [P(p) for p in s["bones"]]
            a.plot([x for x, _ in b], [y for _, y in b], "b-", lw=2)
            for r, t in zip(s["feather_roots"], s["feather_tips"]):
                a.plot([P(r)[0], P(t)[0]], [P(r)[1], P(t)[1]], "b-", lw=0.8)
            ln = [P(p) for p in s["line"]]
            a.plot([x for x, _ in ln], [y for _, y in ln], "r.-", lw=1, ms=3)
            for le, te in zip(s["section_leading"], s["section_trailing"]):
                a.plot([P(le)[0], P(te)[0]], [P(le)[1], P(te)[1]], "g-", lw=0.5)
            a.set_aspect("equal")
            a.set_xlim(-0.05, 0.75)
            a.set_ylim(-0.6, 0.3) if row == 0 else a.set_ylim(-0.65, 0.65)
            a.tick_params(labelsize=6)
            if j == 0:
                a.set_ylabel(vl, fontsize=7)
            a.set_xlabel(ul, fontsize=7)
            if row == 0:
                a.set_title("t/T = %.2f" % (s["t_over_T"] % 1.0), fontsize=8)
    fig.suptitle("Right wing, lifting line (red) and its sections (green): top and rear (cf. fig. 4)",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "coupling_wing.png"), dpi=120)
    plt.close(fig)


def plot_alpha(out):
    """coupling_alpha.png: angle of attack along the right wing's span at mid-downstroke and
    mid-upstroke of the last period (line_points.csv): the solver's (with the induced velocity),
    the quasi-steady estimate (free stream minus the point's velocity) and the geometric
    incidence; the polar tables' range (-10..16 deg) shaded; with the separation lag, the
    attachment f and its static value on the right axis."""
    path = os.path.join(out, "line_points.csv")
    if not os.path.exists(path):
        return
    d = read_csv(path)
    times = sorted(set(d["t_over_T"]))
    if not times:
        return
    fig, ax = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for a, target, name in ((ax[0], 0.0, "mid-downstroke"), (ax[1], 0.5, "mid-upstroke")):
        t = min(times, key=lambda x: abs((x % 1.0) - target))
        idx = [i for i, x in enumerate(d["t_over_T"]) if x == t and d["side"][i] == 0]
        eta = [d["eta_root_to_tip"][i] for i in idx]
        a.axhspan(-10, 16, color="0.9", zorder=0, label="AS6092 tables")
        a.plot(eta, [d["alpha_deg"][i] for i in idx], "b.-", label="solver (with induced)")
        a.plot(eta, [d["alpha_qs_deg"][i] for i in idx], "r.--", label="quasi-steady (no induced)")
        a.plot(eta, [d["alpha_geo_deg"][i] for i in idx], "k:", label="geometric incidence")
        a.set_xlabel("span fraction along the line (root 0, tip 1)")
        a.set_title("%s (t/T = %.3f)" % (name, t))
        a.set_ylim(-60, 60)
        if "attachment" in d:  # separation lag (polar/separation.hpp): f and its static value
            b = a.twinx()
            b.plot(eta, [d["attachment"][i] for i in idx], "g.-", lw=0.8, label="attachment f")
            b.plot(eta, [d["attachment_static"][i] for i in idx], "g:", lw=0.8,
                   label="static f_st(alpha)")
            b.set_ylim(-0.05, 2.05)
            b.set_yticks([0, 0.5, 1])
            b.tick_params(labelsize=7, colors="g")
            if target == 0.5:
                b.set_ylabel("attachment (1 attached, 0 separated)", color="g", fontsize=8)
            b.legend(fontsize=7, loc="lower right")
    ax[0].set_ylabel("angle of attack (deg)")
    ax[0].legend(fontsize=7, loc="upper left")
    fig.suptitle("Right wing: angle of attack along the lifting line")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "coupling_alpha.png"), dpi=120)
    plt.close(fig)


def _grid(d, ycol, key):
    xs = sorted(set(d["x_m"]))
    ys = sorted(set(d[ycol]))
    ix = {x: i for i, x in enumerate(xs)}
    iy = {y: j for j, y in enumerate(ys)}
    z = [[0.0] * len(xs) for _ in ys]
    for x, y, v in zip(d["x_m"], d[ycol], d[key]):
        z[iy[y]][ix[x]] = v
    return xs, ys, z


def plot_frozen(out):
    top, side = os.path.join(out, "wake_top.csv"), os.path.join(out, "wake_side.csv")
    if not (os.path.exists(top) and os.path.exists(side)):
        return
    dt, ds = read_csv(top), read_csv(side)
    if not dt["x_m"] or not ds["x_m"]:
        return
    vmax = max(max(dt["omega_max_real_1_s"]), 1e-12)
    fig, axs = plt.subplots(2, 2, figsize=(14, 5.5))
    ax = [axs[0][0], axs[1][0], axs[0][1], axs[1][1]]
    panels = ((dt, "y_m", "omega_max_frozen_1_s", "frozen wake, top view", "Y (m)", 1),
              (dt, "y_m", "omega_max_real_1_s", "computed wake, top view", "Y (m)", 1),
              (ds, "z_m", "omega_max_frozen_1_s", "frozen wake, side view", "-Z (m)", -1),
              (ds, "z_m", "omega_max_real_1_s", "computed wake, side view", "-Z (m)", -1))
    for a, (d, ycol, key, title, ylab, sg) in zip(ax, panels):
        xs, ys, z = _grid(d, ycol, key)
        if sg < 0:  # draw up = -Z
            ys = [-y for y in ys][::-1]
            z = z[::-1]
        m = a.pcolormesh(xs, ys, z, shading="auto", cmap="viridis", vmin=0, vmax=0.6 * vmax)
        a.set_title(title, fontsize=9)
        a.set_ylabel(ylab)
        a.set_aspect("equal")
        fig.colorbar(m, ax=a, fraction=0.02, pad=0.01, label="max |omega| (1/s)")
    for a in (ax[1], ax[3]):
        a.set_xlabel("X (m), frame D (bird at the origin, flying toward +X)")
    fig.suptitle("Frozen-wake assumption vs the computed wake (cf. paper fig. 12)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "coupling_frozen_wake.png"), dpi=110)
    plt.close(fig)


def main():
    out = sys.argv[1]
    os.makedirs(os.path.join(out, "plots"), exist_ok=True)
    ts = os.path.join(out, "timeseries.csv")
    fine = os.path.join(out, "timeseries_refined.csv")
    if os.path.exists(ts):
        plot_forces(out, read_csv(ts), read_csv(fine) if os.path.exists(fine) else None)
    plot_wing(out)
    plot_alpha(out)
    plot_frozen(out)


if __name__ == "__main__":
    main()
