"""dz sim part3 plots (Figs. 15 and 16 of the paper): delta against time for T = 1 s and 2 s,
each method driving (Fig. 15) and delta_p driving with the would-be delta_Z, delta_C (Fig. 16).
Reads trace.csv."""
import os

import studies_common as sc

out = sc.folder_arg()
rows = sc.read_csv(out, "trace.csv")
COL = {"p": "#2b5d8a", "Z": "#c0392b", "C": "#27ae60"}
for fig_name, title in (("part3_fig15.png", "Fig. 15: each method drives its own loop"),
                        ("part3_fig16.png", r"Fig. 16: $\delta_p$ drives, would-be $\delta_Z$, $\delta_C$")):
    fig, ax = sc.plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    for k, T in enumerate(("1", "2")):
        sel = [r for r in rows if float(r["T_s"]) == float(T)]
        for m in ("p", "Z", "C"):
            if fig_name == "part3_fig15.png":
                r = [x for x in sel if x["driver"] == m]
                lab = r"$\delta_%s$ driving" % m
            else:
                r = [x for x in sel if x["driver"] == "p"]
                lab = r"$\delta_%s$" % m + ("" if m == "p" else " (would-be)")
            ax[k].plot(sc.column(r, "t_s"), sc.column(r, "delta_" + m), color=COL[m], lw=1.0,
                       label=lab, alpha=0.9)
        ax[k].set_ylabel(r"$\delta$ [-], T = %s s" % T)
        ax[k].set_ylim(-0.05, 1.1)
        ax[k].legend(fontsize=8, loc="lower left", ncol=3)
    ax[1].set_xlabel("time [s]")
    ax[0].set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, fig_name))
