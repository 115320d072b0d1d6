"""dz sim part2 plots: danger-zone volume distributions (paper Fig. 12) and volume-ratio
distributions (paper Fig. 13) from OUT_DIR/volumes.csv."""
import json
import os

import studies_common as sc

out = sc.folder_arg()
rows = sc.read_csv(out, "volumes.csv")
summary = json.load(open(os.path.join(out, "summary.json")))
n = summary["runs"]
mu = {m: sc.column(rows, "mu_" + m) for m in ("S", "Z", "p", "pa")}

fig, ax = sc.plt.subplots(figsize=(6, 4))
sc.violin_box(ax, [[v * 1e3 for v in mu[m]] for m in ("S", "Z", "p", "pa")],
              ["$\\mu_S$", "$\\mu_Z$", "$\\mu_p$", "$\\mu_{pa}$"], "danger-zone volume (dm$^3$)",
              log=True)
zero = sum(1 for v in mu["p"] if v <= 0)
ax.set_title("Part II: volumes of the union of all links' zones, %d states\n(cf. paper Fig. 12;"
             " %d states with an empty zone not shown)" % (n, zero), fontsize=10)
fig.tight_layout()
fig.savefig(os.path.join(out, "part2_volumes.png"))

keep = [i for i, p in enumerate(mu["p"]) if p > 0]
ratio = {m: [mu[m][i] / mu["p"][i] for i in keep] for m in ("S", "Z", "pa")}
r = summary["ratios"]
fig, axes = sc.plt.subplots(1, 2, figsize=(8, 4), gridspec_kw={"width_ratios": [2, 1]})
sc.violin_box(axes[0], [ratio["S"], ratio["Z"]], ["$\\mu_S/\\mu_p$", "$\\mu_Z/\\mu_p$"],
              "ratio of volumes (1)", log=True)
rm = summary["ratios_of_means"]
axes[0].set_title("mean of ratios %.2f / %.2f, ratio of means %.2f / %.2f\n(paper ~10 / ~3)"
                  % (r["S/p"], r["Z/p"], rm["S/p"], rm["Z/p"]), fontsize=9)
sc.violin_box(axes[1], [ratio["pa"]], ["$\\mu_{pa}/\\mu_p$"], "ratio of volumes (1)", log=True)
axes[1].set_title("mean of ratios %.3f, ratio of means %.3f\n(paper < 0.8)"
                  % (r["pa/p"], rm["pa/p"]), fontsize=9)
fig.suptitle("Part II: ratios of danger-zone volumes, %d states (cf. paper Fig. 13)" % n)
fig.tight_layout()
fig.savefig(os.path.join(out, "part2_ratios.png"))
