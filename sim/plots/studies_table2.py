"""dz sim table2 plot: time of one collision query per method (distribution per query, log
scale), with the paper's Table II FCL figures marked, from OUT_DIR/queries.csv."""
import json
import os

import studies_common as sc

out = sc.folder_arg()
rows = sc.read_csv(out, "queries.csv")
summary = json.load(open(os.path.join(out, "summary.json")))
names = ["analytic_gjk", "hull435_gjk", "ccd_gjk", "ccd_mpr", "fcl_gjk_hull", "fcl_obbrss"]
labels = ["ours:\nanalytic\n+ GJK", "ours:\nhull 434\n+ GJK", "libccd\nGJK\nhull 434",
          "libccd\nMPR\nhull 434", "FCL\nGJK\nhull 434", "FCL\nOBBRSS\nexact mesh"]
fig, ax = sc.plt.subplots(figsize=(8, 4.5))
sc.violin_box(ax, [sc.column(rows, "us_" + n) for n in names], labels, "time per query (us)",
              log=True)
paper = summary["paper_us"]
ax.scatter([5, 6], [sc.math.log10(paper["fcl_gjk_hull"]["mean"]), sc.math.log10(paper["fcl_obb"]["mean"])],
           marker="*", s=120, color="#e67e22", zorder=4, label="paper Table II (FCL, their machine)")
ax.legend(loc="upper left", fontsize=8)
ax.set_title("Table II: one query, zone vs ~100-vertex convex obstacle, %d pairs" % summary["runs"],
             fontsize=10)
fig.tight_layout()
fig.savefig(os.path.join(out, "table2.png"))
