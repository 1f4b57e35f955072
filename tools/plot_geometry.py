#!/usr/bin/python3
"""Draw synthetic wing contours and lifting lines (the analogue of the paper's figure 4).

Reads the CSV written by build/<dir>/studies/geometry_figure_csv (columns pose, kind,
index, x, y, z in m, frame I: X forward, Y right, Z down) and draws, for each pose, a top view
(Y across, X up = forward) of the bones and feathers (blue), leading and trailing edges (green),
the first-guess quarter-chord line (grey, dashed), the extracted lifting line (red) and some of
its chords (thin red), plus a rear view (Y across, -Z up) of the same.

usage: tools/plot_geometry.py IN.csv OUT.png [--poses 0,3,6]
"""
import argparse
import csv
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    data = defaultdict(lambda: defaultdict(list))
    with open(path) as f:
        for r in csv.DictReader(f):
            data[int(r["pose"])][r["kind"]].append(
                (int(r["index"]), float(r["x"]), float(r["y"]), float(r["z"])))
    for pose in data.values():
        for k in pose:
            pose[k].sort()
    return data


def xyz(rows):
    return [r[1] for r in rows], [r[2] for r in rows], [r[3] for r in rows]


def draw(ax, pose, view):
    # top: horizontal = Y, vertical = X (forward up); rear: horizontal = Y, vertical = -Z (up)
    def hv(rows):
        x, y, z = xyz(rows)
        return (y, x) if view == "top" else (y, [-v for v in z])

    ax.plot(*hv(pose["bone"]), "-o", color="tab:blue", ms=3, lw=2)
    for r, t in zip(pose["feather_root"], pose["feather_tip"]):
        ax.plot(*hv([r, t]), "-", color="tab:blue", lw=1)
    ax.plot(*hv(pose["leading_edge"]), "-", color="tab:green", lw=1.5)
    ax.plot(*hv(pose["trailing_edge"]), "-", color="tab:green", lw=1.5)
    if pose["first_guess"]:
        ax.plot(*hv(pose["first_guess"]), "--", color="0.5", lw=1)
    if pose["line"]:
        ax.plot(*hv(pose["line"]), "-", color="tab:red", lw=1.5)
        le, te = pose["section_le"], pose["section_te"]
        step = max(1, len(le) // 12)
        for i in range(0, len(le), step):
            ax.plot(*hv([le[i], te[i]]), "-", color="tab:red", lw=0.5)
    ax.set_aspect("equal")
    ax.grid(True, lw=0.3)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("csv")
    p.add_argument("png")
    p.add_argument("--poses", default=None, help="comma-separated pose numbers (default: all)")
    a = p.parse_args()
    data = load(a.csv)
    poses = sorted(data) if a.poses is None else [int(v) for v in a.poses.split(",")]
    fig, axes = plt.subplots(2, len(poses), figsize=(2.6 * len(poses), 6.0), squeeze=False)
    for j, k in enumerate(poses):
        draw(axes[0][j], data[k], "top")
        draw(axes[1][j], data[k], "rear")
        axes[0][j].set_title(f"t/T = {k}/{max(data) + 1}", fontsize=9)
    axes[0][0].set_ylabel("top view: X (m)")
    axes[1][0].set_ylabel("rear view: -Z (m)")
    for ax in axes[1]:
        ax.set_xlabel("Y (m)")
    fig.tight_layout()
    fig.savefig(a.png, dpi=130)


if __name__ == "__main__":
    main()
