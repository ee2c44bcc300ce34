# %% [markdown]
# # Modal check: Tables 2-4, Fig. 7, the Campbell diagram and the unbalance response
# Reads a job directory written by the modal stage (`python -m pipeline` or `stage=modal`) and sets
# our values next to the exact references and the paper's printed ones.
# Set `TIPRUB_RUN_DIR` (default: the newest `outputs/runs/*` holding a `table2.parquet`).
# Open as a notebook with `jupytext --to ipynb notebooks/modal_report.py`.

# %%
import json

import matplotlib.pyplot as plt
import pandas as pd
import pyarrow.parquet as pq

from pipeline.report import report_dir, save_figures, show

plt.close("all")  # a fresh report: only this notebook's figures are saved below

RUN_DIR = report_dir("modal")


def table(name):
    return pd.read_parquet(RUN_DIR / f"{name}.parquet")


def meta(name):
    return {k.decode()[7:]: v.decode() for k, v in (pq.read_schema(RUN_DIR / f"{name}.parquet").metadata or {}).items()
            if k.startswith(b"tiprub.")}


# %% [markdown]
# ## Table 2: the cantilever with a tip mass
# `paper_value_matches_ratio` is the mass ratio whose exact value is nearest the printed one: where it
# differs from the row's own ratio the printed row is shifted (docs/paper-notes.md).

# %%
t2 = table("table2")
show(t2[t2["mode"] <= 3].pivot_table(index="mass_ratio", columns="mode",
                                     values=["xi_model", "xi_exact", "xi_paper", "rel_error_model",
                                             "rel_error_paper"]).round(5),
     "Table 2: xi of modes 1-3, ours (xi_model), exact, the paper's printed value, and the errors")

# %% [markdown]
# ## Table 3: tip mass and rotary inertia, both bases

# %%
t3 = table("table3")
show(t3[t3["mode"] <= 3].pivot_table(index="inertia_ratio", columns="mode",
                                     values=["xi_exact", "xi_paper", "rel_error_paper_basis",
                                             "rel_error_legendre_basis", "rel_error_paper"]).round(5),
     "Table 3: xi of modes 1-3, exact and the paper's printed value, the errors of both bases and of the paper")

# %% [markdown]
# ## Table 4: one blade, stationary and rotating

# %%
show(table("table4").T, "Table 4: one blade, stationary and rotating (ours, exact or reference, the paper's)")

# %% [markdown]
# ## Fig. 7: the spinning tip-disk cantilever (exact lines, model markers)

# %%
f7 = table("fig7")
fig, ax = plt.subplots(figsize=(8, 5), num="fig7_spinning_tip_disk_cantilever")
for (fam, mode), g in f7.groupby(["family", "mode"]):
    line, = ax.plot(g.spin, g.xi_exact, "-" if fam == "forward" else "--", label=f"{fam} {mode} (exact)")
    ax.plot(g.spin, g.xi_paper_basis, "o", ms=3, color=line.get_color())
    ax.plot(g.spin, g.xi_legendre_basis, "x", ms=4, color=line.get_color())
ax.set(xlabel="spin s = Omega l^2 sqrt(rho A / EI)", ylabel="xi", title="Fig. 7 (o paper basis, x Legendre basis)")
ax.legend(fontsize="small")
fig.tight_layout()
print(f"largest error, paper basis: {f7.rel_error_paper_basis.abs().max():.2e}, "
      f"Legendre basis: {f7.rel_error_legendre_basis.abs().max():.2e}")

# %% [markdown]
# ## Campbell diagram of the bladed rotor, critical speeds and the system modes

# %%
camp, crit = table("campbell"), table("critical_speeds")
warnings = json.loads(meta("campbell").get("unstable_branches", "[]"))
print("blade angles:", meta("campbell").get("blade_angles"), "| unstable branches:", warnings or "none")
fig, ax = plt.subplots(figsize=(9, 5.5), num="campbell_diagram")
for (fam, mode), g in camp.groupby(["family", "mode"]):
    ax.plot(g.speed_rpm, g.frequency_hz, "-" if fam == "forward" else "--", lw=1.8, label=f"shaft {fam} {mode}")
every = table("campbell_all")
blades = every[every.family == "blade"]
for (nd, mode), g in blades.groupby(["nodal_diameter", "mode"]):  # the blade families, by nodal diameter
    g = g.sort_values("speed_rpm")
    ax.plot(g.speed_rpm, g.frequency_hz, color="0.6", lw=0.6, label="blade modes (by nodal diameter)"
            if (nd, mode) == min(blades.groupby(["nodal_diameter", "mode"]).groups) else None)
for nd, g in blades.groupby("nodal_diameter"):
    last = g[g.speed_rpm == g.speed_rpm.max()].frequency_hz.min()
    ax.annotate(f"{nd}ND", (g.speed_rpm.max(), last), fontsize=6, color="0.4", xytext=(2, 0),
                textcoords="offset points")
rpm = camp.speed_rpm.drop_duplicates()
for k, style in ((1, "k:"), (2, "k-.")):
    ax.plot(rpm, k * rpm / 60.0, style, lw=0.8, label=f"{k}X")
ax.plot(crit.speed_rpm, crit.frequency_hz, "ko", label="critical speeds")
ax.set(xlabel="speed [rpm]", ylabel="whirl frequency [Hz]", title="Campbell diagram",
       ylim=(0, 1.1 * max(camp.frequency_hz.max(), 2 * rpm.max() / 60.0)))
ax.legend(fontsize="small", loc="upper left")
fig.tight_layout()
show(crit, "Critical speeds (forward and backward whirl crossing 1X)")

# %%
modes = table("system_modes")
show(modes[modes.kind == "shaft bending"][["speed_rpm", "frequency_hz", "family", "whirl", "shaft_share",
                                           "log_decrement"]].round(4), "System modes: the shaft-bending ones")

# %% [markdown]
# ## Fig. 6: unbalance response at the tabulated bearing

# %%
unb = table("unbalance_response")
fig, ax = plt.subplots(figsize=(8, 4), num="fig6_unbalance_response")
ax.semilogy(unb.speed_rpm, unb.u_amplitude, label="u")
ax.semilogy(unb.speed_rpm, unb.v_amplitude, "--", label="v")
ax.set(xlabel="speed [rpm]", ylabel="amplitude [m]", title=f"Fig. 6: bearing {unb.station.iloc[0]}")
ax.legend()
fig.tight_layout()

# %% [markdown]
# Run as a plain script (`TIPRUB_RUN_DIR=... python notebooks/modal_report.py`), the figures are also
# saved as PNG files into `<run dir>/report/`.

# %%
save_figures(RUN_DIR, "modal")
