"""dz sim table3 plot: mean relative volume error per Comau link, ours beside the paper's
Table III, from OUT_DIR/table3.csv."""
import os

import studies_common as sc

out = sc.folder_arg()
rows = sc.read_csv(out, "table3.csv")
links = [int(r["link"]) for r in rows]
paper = sc.column(rows, "paper_percent")
ours = sc.column(rows, "a_mean_percent")
se = sc.column(rows, "a_se_percent")
hull = sc.column(rows, "b_mean_percent")

fig, ax = sc.plt.subplots(figsize=(6.5, 4))
w = 0.27
ax.bar([l - w for l in links], paper, w, label="paper, Table III", color="#bbbbbb")
ax.bar(links, ours, w, yerr=[2 * s for s in se], capsize=3,
       label="ours: round cone (a), +-2 SE", color="#2b5d8a")
if any(h != 0 for h in hull):
    ax.bar([l + w for l in links], hull, w, label="ours: SampledHull200 (b)", color="#8fb3d9")
ax.set_xlabel("Comau Smart SiX link")
ax.set_ylabel("mean relative volume error vs exact zone (%)")
ax.set_xticks(links)
ax.legend(fontsize=8)
ax.set_title("Table III: convex hull vs exact danger zone", fontsize=10)
fig.tight_layout()
fig.savefig(os.path.join(out, "table3.png"))
