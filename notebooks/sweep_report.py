# %% [markdown]
# # Clearance study: Figs. 13-15 next to the paper
# Reads a sweep directory aggregated by `python -m pipeline -m ...` (or
# `python -m pipeline stage=stiffness sweep_dir=...`). Set `TIPRUB_SWEEP_DIR` (default: the newest
# `outputs/sweeps/*` holding a `sweep_summary.parquet`).

# %%
import json

import matplotlib.pyplot as plt
import pandas as pd
import pyarrow.parquet as pq

from pipeline.report import report_dir, save_figures, show

plt.close("all")  # a fresh report: only this notebook's figures are saved below

SWEEP_DIR = report_dir("sweep")

# %%
summary = pd.read_parquet(SWEEP_DIR / "sweep_summary.parquet")
fig13, fig14, fig15 = (pd.read_parquet(SWEEP_DIR / f"{n}.parquet") for n in ("fig13", "fig14", "fig15"))
meta = pq.read_schema(SWEEP_DIR / "fig14.parquet").metadata
peak = json.loads(meta[b"tiprub.clearance_ratio_of_peak"])
print("jobs:", len(summary), "| not ok:", summary[summary.job_status != "ok"].job.tolist())
columns = [c for c in ("job", "job_status", "clearance", "filler_stiffness", "peak_disk_radial", "peak_contact_load",
                       "peak_transit_contact_load") if c in summary.columns]
show(summary[columns], "The sweep's jobs (SI units: clearance and movement in m, loads in N, K_rub in N/m)")

# %% [markdown]
# The paper's values (Section 8.1): effective stiffness peaks at clearance/R = 0.013; at
# clearance/R = 0.03 the non-dimensional peak load falls from 11.5 (air gap) to 6.5 (K_rub = 20 MN/m);
# 1749 MN/m (elastic) and 190 MN/m (with the air gap) at 5 cm.

# %%
paper = pd.DataFrame({"quantity": ["clearance/R of peak stiffness", "load ratio at 0.03, air gap",
                                   "load ratio at 0.03, K_rub = 20 MN/m"], "paper": [0.013, 11.5, 6.5]})
paper["ours"] = [peak, float("nan"), float("nan")]
for i, k in ((1, 0.0), (2, 2e7)):
    g = fig15[fig15.filler_stiffness == k].sort_values("clearance_ratio")
    if len(g) >= 2:
        paper.loc[i, "ours"] = float(pd.Series(g.load_ratio.values, index=g.clearance_ratio.values)
                                     .reindex(sorted(set(g.clearance_ratio) | {0.03})).interpolate("index")[0.03])
show(paper, "Next to the paper's printed values (Section 8.1)")

# %% [markdown]
# One quantity per axis; the paper's points, where its text gives them, as black stars.

# %%
fig, ax = plt.subplots(2, 2, figsize=(12, 8), num="figs13_14_15_against_clearance")
ax[0, 0].plot(fig13.clearance_ratio, fig13.load_ratio, "o-")
ax[0, 0].set(title="Fig. 13: peak contact load", xlabel="clearance / R", ylabel="peak contact load / unbalance force")
ax[0, 1].plot(fig13.clearance_ratio, fig13.movement_ratio, "s-")
ax[0, 1].set(title="Fig. 13: peak disk-centre movement", xlabel="clearance / R", ylabel="peak movement / R")
ax[1, 0].plot(fig14.clearance_ratio, fig14.effective_stiffness / 1e6, "o-", label="peak load / overshoot")
if "effective_stiffness_transit" in fig14:
    ax[1, 0].plot(fig14.clearance_ratio, fig14.effective_stiffness_transit / 1e6, "^--",
                  label="load over the blade's transit / overshoot")
ax[1, 0].axvline(0.013, color="k", ls=":", label="paper: peak at 0.013")
ax[1, 0].set(title="Fig. 14: effective stiffness", xlabel="clearance / R", ylabel="effective stiffness [MN/m]")
ax[1, 0].legend(fontsize="small")
for k, g in fig15.groupby("filler_stiffness"):
    ax[1, 1].plot(g.clearance_ratio, g.load_ratio, "o-", label=f"K_rub = {k / 1e6:g} MN/m")
ax[1, 1].plot([0.03, 0.03], [11.5, 6.5], "k*", ms=10, label="paper at 0.03: 11.5 (air gap), 6.5 (20 MN/m)")
ax[1, 1].set(title="Fig. 15: peak tip-rub load", xlabel="clearance / R", ylabel="peak load / unbalance force")
ax[1, 1].legend(fontsize="small")
fig.tight_layout()


# %% [markdown]
# Run as a plain script (`TIPRUB_SWEEP_DIR=... python notebooks/sweep_report.py`), the figures are also
# saved as PNG files into `<sweep dir>/report/`.

# %%
save_figures(SWEEP_DIR, "sweep")
