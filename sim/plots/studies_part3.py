"""dz sim part3 plots (Figs. 15 and 16 of the paper): delta against time for T = 1 s and 2 s,
each method driving (Fig. 15) and delta_p driving with the would-be delta_Z, delta_C (Fig. 16);
part3_variants.png: p and pa on the mesh's vertices against p_tri, pa_tri, Z_tri, C_tri on its
triangles;
part3_limiting.png: delta_Z / delta* at the steps where the exact delta* binds (delta_p driving),
against the speed factor of the limiting (link, vertex) pair. Reads trace.csv, limiting.csv."""
import os

import studies_common as sc

out = sc.folder_arg()
rows = sc.read_csv(out, "trace.csv")
COL = {"p": "#2b5d8a", "Z": "#c0392b", "C": "#27ae60", "pa": "#8e44ad", "p_tri": "#2b5d8a",
       "pa_tri": "#8e44ad", "Z_tri": "#c0392b", "C_tri": "#27ae60"}
STYLE = {"p_tri": "--", "pa_tri": "--", "Z_tri": "--", "C_tri": "--"}


def label(m):
    base, tri = (m[:-4], True) if m.endswith("_tri") else (m, False)
    return r"$\delta_{%s}$" % base + (" triangles" if tri else "")


for fig_name, title, methods in (
        ("part3_fig15.png", "Fig. 15: each method drives its own loop (vertices)", ("p", "Z", "C")),
        ("part3_fig16.png", r"Fig. 16: $\delta_p$ drives, would-be $\delta_Z$, $\delta_C$", ("p", "Z", "C")),
        ("part3_variants.png", "Against the triangles (dashed) and p, pa on the vertices (solid)",
         ("p", "pa", "p_tri", "pa_tri", "Z_tri", "C_tri"))):
    fig, ax = sc.plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for k, T in enumerate(("1", "2")):
        sel = [r for r in rows if float(r["T_s"]) == float(T)]
        for m in methods:
            if fig_name == "part3_fig16.png":
                r = [x for x in sel if x["driver"] == "p"]
                y = sc.column(r, "delta_" + m)
                lab = r"$\delta_%s$" % m + ("" if m == "p" else " (would-be)")
            else:
                r = [x for x in sel if x["driver"] == m]
                y = sc.column(r, "delta")
                lab = label(m) + " driving"
            if not r:
                continue
            ax[k].plot(sc.column(r, "t_s"), y, color=COL[m], lw=1.0, ls=STYLE.get(m, "-"),
                       label=lab, alpha=0.9)
        ax[k].set_ylabel(r"$\delta$ [-], T = %s s" % T)
        ax[k].set_ylim(-0.05, 1.1)
        if ax[k].get_legend_handles_labels()[0]:
            ax[k].legend(fontsize=8, loc="lower right", ncol=3)  # all methods are at 1 there
    ax[1].set_xlabel("time [s]")
    ax[0].set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, fig_name))

lim = [r for r in sc.read_csv(out, "limiting.csv") if 0 < float(r["delta_exact"]) < 1]
if not lim:
    raise SystemExit(0)  # no p loop in this run
fig, ax = sc.plt.subplots(1, 1, figsize=(7, 4.5))
for T, mk in (("1", "o"), ("2", "s")):
    r = [x for x in lim if float(x["T_s"]) == float(T)]
    ax.scatter([float(x["speed_factor"]) for x in r],
               [float(x["delta_Z"]) / float(x["delta_exact"]) for x in r], s=8, marker=mk,
               alpha=0.5, label="T = %s s (%d steps)" % (T, len(r)))
ax.plot([0, 1], [0, 1], color="grey", lw=0.8, ls=":", label="speed factor alone")
ax.set_xlabel(r"speed factor $Q(s^*)/\max_s Q$ of the limiting pair [-]")
ax.set_ylabel(r"$\delta_Z / \delta^*$ [-]")
ax.set_xlim(0, 1.02)
ax.set_ylim(0, 1.02)
ax.set_title(r"Where eq. 8 loses: $\delta_p$ driving, steps with $0 < \delta^* < 1$", fontsize=10)
ax.legend(fontsize=8, loc="upper left")
fig.tight_layout()
fig.savefig(os.path.join(out, "part3_limiting.png"))
