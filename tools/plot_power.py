#!/usr/bin/python3
"""Figure of the power table (scenario kind `power-table`; paper section 5.3, tables 2-3).

Usage: /usr/bin/python3 tools/plot_power.py OUTDIR

Reads OUTDIR/power_table.csv (one row per flight: speed_m_s, quasi_steady, trimmed, P_W,
P_aero_W, P_dampers_W, COT, P_paper_W, COT_paper) and OUTDIR/summary.json (the allometric
minima of table 2), and writes plots/power_table.png: the trimmed power and the cost of
transport against the speed for each lift model (open markers: not trimmed), the work on the air
(dotted), the paper's table 3 (black) and the allometric minima (grey lines: Norberg, Butler).
Debian python3-matplotlib (Agg).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    out = sys.argv[1]
    path = os.path.join(out, "power_table.csv")
    if not os.path.exists(path):
        return
    with open(path, newline="") as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    if not rows:
        return
    allo = {}
    try:
        with open(os.path.join(out, "summary.json")) as f:
            allo = json.load(f).get("results", {}).get("allometric", {})
    except (OSError, ValueError):
        pass
    os.makedirs(os.path.join(out, "plots"), exist_ok=True)
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    for qs, colour, name in ((0.0, "b", "separation lag"), (1.0, "r", "quasi-steady (paper's)")):
        r = sorted((x for x in rows if x["quasi_steady"] == qs), key=lambda x: x["speed_m_s"])
        if not r:
            continue
        V = [x["speed_m_s"] for x in r]
        for a, key in ((ax[0], "P_W"), (ax[1], "COT")):
            a.plot(V, [x[key] for x in r], colour + "-", label=name)
            for x in r:
                a.plot(x["speed_m_s"], x[key], colour + "o",
                       mfc=colour if x["trimmed"] > 0.5 else "none")
        ax[0].plot(V, [x["P_aero_W"] for x in r], colour + ":", lw=1.0,
                   label=name + ": work on the air")
    paper = sorted({(x["speed_m_s"], x["P_paper_W"], x["COT_paper"]) for x in rows
                    if x["P_paper_W"] == x["P_paper_W"]})
    if paper:
        ax[0].plot([p[0] for p in paper], [p[1] for p in paper], "ks--", label="paper, table 3")
        ax[1].plot([p[0] for p in paper], [p[2] for p in paper], "ks--", label="paper, table 3")
    for key, lab, ls in (("norberg_P_min_W", "Norberg P_min", "-."), ("butler_P_min_W", "Butler P_min", ":")):
        if key in allo:
            ax[0].axhline(allo[key], color="0.5", ls=ls, label=lab)
    for key, lab, ls in (("norberg_COT_min", "Norberg COT_min", "-."), ("butler_COT_min", "Butler COT_min", ":")):
        if key in allo:
            ax[1].axhline(allo[key], color="0.5", ls=ls, label=lab)
    ax[0].set_ylabel("trimmed power (W, wing joints)")
    ax[1].set_ylabel("cost of transport P / (W V)")
    for a in ax:
        a.set_xlabel("flight speed (m/s)")
        a.legend(fontsize=7)
    fig.suptitle("Power and cost of transport of the trimmed flight (cf. paper table 3; open: not trimmed)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "power_table.png"), dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    main()
