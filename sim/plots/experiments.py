"""dz sim experiments plot: the paper's Figs. 19-21 side by side: tool speed, separation and the
scaling factor delta against time for the human far, near and too close. Reads trace.csv."""
import os

import studies_common as sc

out = sc.folder_arg()
rows = sc.read_csv(out, "trace.csv")
names = ["human far (Fig. 19)", "human near (Fig. 20)", "human too close (Fig. 21)"]
fig, ax = sc.plt.subplots(3, 3, figsize=(12, 7.5), sharex="col")
for k in range(3):
    r = [x for x in rows if int(x["run"]) == k]
    t = sc.column(r, "t_s")
    ax[0][k].plot(t, [1000 * v for v in sc.column(r, "tool_speed_mps")], color="#2b5d8a")
    ax[0][k].set_title(names[k], fontsize=10)
    ax[1][k].plot(t, sc.column(r, "separation_m"), color="#c0392b")
    ax[2][k].plot(t, sc.column(r, "delta"), color="#2b5d8a", label=r"$\delta_p$")
    ax[2][k].plot(t, [min(1.0, v) for v in sc.column(r, "delta_ref")], color="#999999",
                  ls="--", lw=0.8, label=r"referee $\delta^*$ (true capsule)")
    ax[2][k].set_ylim(-0.05, 1.1)
    ax[2][k].set_xlabel("time [s]")
ax[0][0].set_ylabel("tool speed [mm/s]")
ax[1][0].set_ylabel("separation zone-human [m]")
ax[2][0].set_ylabel(r"scaling factor $\delta$ [-]")
ax[2][0].legend(fontsize=8, loc="lower right")
fig.tight_layout()
fig.savefig(os.path.join(out, "experiments.png"))
