#!/usr/bin/python3
"""Plots of `dz demo` (docs/simulator.md section 6), styled after the paper's Figs. 19-21:
delta, tool speed and separation against time, with the human's phases shaded, and a top view
of the cell. Usage: demo_plots.py DIR (reads DIR/demo_*.csv, DIR/human.csv; writes DIR/*.png)."""
import csv
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {"p": ("tab:blue", "-", r"$\delta_p$ (constant $T_b$)"),
         "pa": ("tab:green", "--", r"$\delta_{pa}$ (adaptive $T_b$)"),
         "p_lagged": ("tab:red", ":", r"$\delta_p$, lagged controller")}
PHASES = {"walk_in": ("#eeeeee", "walk in"), "reach": ("#ffd8b0", "reach into path"),
          "stand": ("#f5f5dc", "stand"), "leave": ("#dde8f5", "leave")}


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [r[k] for r in rows] for k in rows[0]} if rows else {}


def col(d, k):
    return [float(x) for x in d[k]]


def shade(ax, human):
    t, ph = col(human, "t_s"), human["phase"]
    start, seen = 0, set()
    for i in range(1, len(t) + 1):
        if i == len(t) or ph[i] != ph[start]:
            c, lab = PHASES[ph[start]]
            ax.axvspan(t[start], t[i - 1], color=c, zorder=0,
                       label=None if ph[start] in seen else "human: " + lab)
            seen.add(ph[start])
            start = i


def main(out):
    human = read(out + "/human.csv")
    runs = {m: read(out + "/demo_%s.csv" % m) for m in STYLE}
    fig, ax = plt.subplots(3, 1, figsize=(10, 8.5), sharex=True)
    for a in ax:
        shade(a, human)
        a.grid(True, alpha=0.3)
    for m, d in runs.items():
        c, ls, lab = STYLE[m]
        t = col(d, "t_s")
        ax[0].plot(t, col(d, "s"), color=c, ls=ls, lw=1.3, label=lab)
        ax[1].plot(t, [1000 * v for v in col(d, "tool_speed_mps")], color=c, ls=ls, lw=1.1, label=lab)
        ax[2].plot(t, col(d, "separation_m"), color=c, ls=ls, lw=1.1, label=lab)
    ax[0].set_ylabel(r"scaling $\delta$ applied [-]")
    ax[0].set_ylim(-0.05, 1.1)
    ax[0].set_title("dz demo: Comau on the bridge path, mocap human walks in, reaches, leaves "
                    "(referee violations: see summary.json)", fontsize=10)
    ax[1].axhline(658, color="k", lw=0.8, ls="--", label="nominal cruise 658 mm/s")
    ax[1].set_ylabel("tool speed [mm/s]")
    ax[2].axhline(0, color="k", lw=0.8)
    ax[2].set_ylabel("true separation [m]")
    ax[2].set_xlabel("time [s]")
    h, lab = ax[0].get_legend_handles_labels()
    ax[0].legend(h, lab, loc="lower left", fontsize=8, ncol=2)
    ax[1].legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(out + "/demo_timeline.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7.5, 6))
    d = runs["p"]
    ax.plot(col(d, "tool_x_m"), col(d, "tool_y_m"), color="tab:blue", lw=2, label="robot tool path (bridge, top view)")
    ax.plot(col(human, "root_x_m"), col(human, "root_y_m"), color="tab:orange", lw=1.5, label="human hips")
    ax.plot(col(human, "hand_x_m"), col(human, "hand_y_m"), color="tab:red", lw=0.8, alpha=0.7, label="human right hand")
    ax.plot([0], [0], "ks", ms=10, label="robot base")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title("dz demo: the cell from above")
    fig.tight_layout()
    fig.savefig(out + "/demo_cell.png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1])
