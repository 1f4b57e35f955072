#!/usr/bin/python3
"""Draw PNG plots from a flapsim run's CSV time series.

Usage: /usr/bin/python3 tools/plot.py OUTDIR

For every OUTDIR/*.csv (timeseries.csv first), the first column is the abscissa (normally t_s)
and the other columns are grouped by their unit suffix (Fz_N and Fx_N share a figure, tau_*_Nm
another, ...): one PNG per group in OUTDIR/plots/, named <csv>_<unit>.png. Column names follow
flapsim's convention `<quantity>_<unit>`. A CSV whose first column does not increase strictly is
a table (e.g. line_points.csv: several points per time), not a time series: it is skipped here
and left to the kind's own plot scripts. Uses Debian's python3-matplotlib (Agg backend).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MAX_LINES = 8


def unit_of(name):
    return name.rsplit("_", 1)[1] if "_" in name else "1"


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        return None, None
    header = rows[0]
    cols = [[] for _ in header]
    for r in rows[1:]:
        if len(r) != len(header):
            continue
        for i, v in enumerate(r):
            try:
                cols[i].append(float(v))
            except ValueError:
                cols[i].append(float("nan"))
    return header, cols


def plot_csv(path, plots_dir):
    header, cols = read_csv(path)
    if header is None:
        return []
    stem = os.path.splitext(os.path.basename(path))[0]
    x_name, x = header[0], cols[0]
    if any(not (b > a) for a, b in zip(x, x[1:])):
        print(f"plot.py: {os.path.basename(path)}: first column not increasing (a table, not a "
              "time series): not plotted here")
        return []
    groups = {}
    for i, name in enumerate(header[1:], start=1):
        groups.setdefault(unit_of(name), []).append(i)
    written = []
    for unit, idx in groups.items():
        for part in range(0, len(idx), MAX_LINES):
            chunk = idx[part:part + MAX_LINES]
            fig, ax = plt.subplots(figsize=(8, 4.5))
            for i in chunk:
                ax.plot(x, cols[i], label=header[i], lw=1.2)
            ax.set_xlabel(x_name.replace("_", " [") + "]" if "_" in x_name else x_name)
            ax.set_ylabel("[" + unit + "]")
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8, loc="best")
            ax.set_title(f"{stem}: quantities in {unit}")
            suffix = f"_{part // MAX_LINES + 1}" if len(idx) > MAX_LINES else ""
            out = os.path.join(plots_dir, f"{stem}_{unit}{suffix}.png")
            fig.tight_layout()
            fig.savefig(out, dpi=110)
            plt.close(fig)
            written.append(out)
    return written


def main(argv):
    if len(argv) != 2 or not os.path.isdir(argv[1]):
        print(__doc__, file=sys.stderr)
        return 2
    out = argv[1]
    plots_dir = os.path.join(out, "plots")
    os.makedirs(plots_dir, exist_ok=True)
    csvs = sorted(f for f in os.listdir(out) if f.endswith(".csv"))
    csvs.sort(key=lambda f: f != "timeseries.csv")
    n = 0
    for f in csvs:
        n += len(plot_csv(os.path.join(out, f), plots_dir))
    print(f"plot.py: wrote {n} PNG(s) to {plots_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
