"""dz sim part1 plots: traversal-time distributions (paper Fig. 9) and ratio distributions
(paper Fig. 10) from OUT_DIR/runs.csv."""
import json
import os

import studies_common as sc

out = sc.folder_arg()
rows = sc.read_csv(out, "runs.csv")
summary = json.load(open(os.path.join(out, "summary.json")))
n = summary["runs"]
T = {m: sc.column(rows, "T_" + m) for m in ("Z", "C", "pa", "p")}

fig, ax = sc.plt.subplots(figsize=(6, 4))
sc.violin_box(ax, [T["Z"], T["C"], T["pa"], T["p"]], ["$T_Z$", "$T_C$", "$T_{pa}$", "$T_p$"],
              "path traversal time (s)")
ax.set_title("Part I: traversal times, %d runs (cf. paper Fig. 9)" % n)
fig.tight_layout()
fig.savefig(os.path.join(out, "part1_times.png"))

r = summary["ratios"]
fig, axes = sc.plt.subplots(1, 2, figsize=(8, 4), gridspec_kw={"width_ratios": [2, 1]})
sc.violin_box(axes[0], [[z / p for z, p in zip(T["Z"], T["p"])],
                        [c / p for c, p in zip(T["C"], T["p"])]],
              ["$T_Z/T_p$", "$T_C/T_p$"], "ratio of traversal times (1)")
axes[0].set_title("mean %.2f (paper > 2) and %.2f (paper 1.45)" % (r["Z/p"], r["C/p"]), fontsize=9)
sc.violin_box(axes[1], [[p / a for p, a in zip(T["p"], T["pa"])]], ["$T_p/T_{pa}$"],
              "ratio of traversal times (1)")
axes[1].set_title("mean %.3f (paper 1.10)" % r["p/pa"], fontsize=9)
fig.suptitle("Part I: ratios of traversal times, %d runs (cf. paper Fig. 10)" % n)
fig.tight_layout()
fig.savefig(os.path.join(out, "part1_ratios.png"))
