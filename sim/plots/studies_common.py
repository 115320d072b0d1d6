"""Shared helpers of the study plots (dz sim part1/part2/table3): CSV reading, paper-style
violin + box plots. Run by dz through /usr/bin/python3 with the output folder as argument."""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FuncFormatter  # noqa: E402

plt.rcParams.update({"font.size": 10, "axes.grid": True, "grid.alpha": 0.3,
                     "savefig.dpi": 130, "figure.dpi": 130})


def read_csv(folder, name):
    with open(os.path.join(folder, name), newline="") as f:
        return list(csv.DictReader(f))


def column(rows, key):
    return [float(r[key]) for r in rows]


def violin_box(ax, data, labels, ylabel, log=False):
    """Violin (distribution) with a box plot inside, as the paper's Figs. 9, 10, 12, 13."""
    pos = list(range(1, len(data) + 1))
    raw = data
    if log:  # violins of log10 values (a KDE on a linear scale is meaningless over decades)
        data = [[math.log10(v) for v in d if v > 0] for d in data]
    parts = ax.violinplot(data, positions=pos, showextrema=False, widths=0.8)
    for body in parts["bodies"]:
        body.set_facecolor("#8fb3d9")
        body.set_edgecolor("#2b5d8a")
        body.set_alpha(0.6)
    ax.boxplot(data, positions=pos, widths=0.18, showfliers=False,
               medianprops={"color": "#c0392b", "linewidth": 1.5})
    means = [sum(d) / len(d) for d in raw]
    if log:
        means = [math.log10(m) for m in means]
        ax.yaxis.set_major_formatter(FuncFormatter(lambda y, _: "%.3g" % (10 ** y)))
    ax.scatter(pos, means, marker="D", color="black", s=18, zorder=3, label="mean")
    ax.set_xticks(pos)
    ax.set_xticklabels(labels)
    ax.set_ylabel(ylabel + (" (log scale)" if log else ""))
    ax.legend(loc="best", fontsize=8)


def folder_arg():
    if len(sys.argv) != 2:
        sys.exit("usage: %s OUT_DIR" % os.path.basename(sys.argv[0]))
    return sys.argv[1]
