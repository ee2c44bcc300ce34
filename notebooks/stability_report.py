# %% [markdown]
# # Stability map: log decrement against speed, boundaries, parametric instability
# Reads a job directory written by `python -m pipeline stage=stability ...` (Eqs. 38-45, Fig. 16).
# Set `TIPRUB_RUN_DIR` (default: the newest `outputs/runs/*` holding a `stability_map.parquet`).
# Open as a notebook with `jupytext --to ipynb notebooks/stability_report.py`.

# %%
import matplotlib.pyplot as plt
import pandas as pd

from pipeline.io.tables import read_units
from pipeline.report import report_dir, save_figures, show

plt.close("all")  # a fresh report: only this notebook's figures are saved below

RUN_DIR = report_dir("stability")
smap = pd.read_parquet(RUN_DIR / "stability_map.parquet")
bounds = pd.read_parquet(RUN_DIR / "boundaries.parquet")
para = pd.read_parquet(RUN_DIR / "parametric.parquet")
name = smap.parameter.iloc[0]
unit = read_units(RUN_DIR / "stability_map.parquet")["value"]
shown = "" if unit in ("", "-") else f" {unit}"  # a ratio has no unit to show
print("parameter:", name, f"[{unit}]", "| values:", [float(v) for v in sorted(smap.value.unique())])

# %% [markdown]
# The least log decrement of the damped modes at each speed (neutral modes, such as blade modes that no
# damping reaches, are left out and counted): below zero the rotor is unstable.

# %%
grid = smap.drop_duplicates(["value", "speed_rpm"])
fig, ax = plt.subplots(figsize=(8, 4.5), num="stability_map")
for value, g in grid.groupby("value"):
    ax.plot(g.speed_rpm, g.min_log_decrement_damped, "o-", ms=3, label=f"{name} = {value:g}{shown}")
ax.axhline(0.0, color="k", lw=0.8)
ax.set(xlabel="speed [rpm]", ylabel="least log decrement (damped modes)", title="stability map")
ax.legend(fontsize="small")
fig.tight_layout()
show(grid.pivot(index="speed_rpm", columns="value", values="neutral_modes").iloc[[0, -1]],
     f"Neutral (undamped) modes at the lowest and highest speed, by {name} [{unit}]")

# %% [markdown]
# The tracked modes (root locus along speed) for each parameter value.

# %%
values = sorted(smap.value.unique())
fig, ax = plt.subplots(1, len(values), figsize=(4.5 * len(values), 4), sharey=True, squeeze=False,
                       num="tracked_modes_log_decrement")
for a, value in zip(ax[0], values):
    for mode, g in smap[smap.value == value].groupby("mode"):
        a.plot(g.speed_rpm, g.log_decrement, "-", label=f"mode {mode} ({g.family.iloc[-1]})")
    a.axhline(0.0, color="k", lw=0.8)
    a.set(title=f"{name} = {value:g}{shown}", xlabel="speed [rpm]")
ax[0][0].set_ylabel("log decrement")
ax[0][-1].legend(fontsize="x-small")
fig.tight_layout()
show(bounds, f"Stability boundaries (value and parameter_value in {unit})")

# %% [markdown]
# Parametric (Mathieu-Hill) instability: growth rate by harmonic balance, with the Floquet checks.

# %%
fig, ax = plt.subplots(figsize=(8, 4), num="parametric_instability")
for amp, g in para.groupby("amplitude"):
    line, = ax.plot(g.speed_rpm, g.growth_rate_hb, "-", label=f"{g.kind.iloc[0]} {amp:g} (harmonic balance)")
    checked = g[g.growth_rate_floquet.notna()]
    ax.plot(checked.speed_rpm, checked.growth_rate_floquet, "x", color=line.get_color(), label="Floquet")
ax.axhline(0.0, color="k", lw=0.8)
ax.set(xlabel="speed [rpm]", ylabel="growth rate [1/s]", title="parametric instability")
ax.legend(fontsize="small")
fig.tight_layout()

# %% [markdown]
# Run as a plain script (`TIPRUB_RUN_DIR=... python notebooks/stability_report.py`), the figures are also
# saved as PNG files into `<run dir>/report/`.

# %%
save_figures(RUN_DIR, "stability")
