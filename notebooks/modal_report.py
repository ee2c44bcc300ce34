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

from pipeline.report import report_dir, save_figures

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
t2[t2["mode"] <= 3].pivot_table(index="mass_ratio", columns="mode",
                                values=["xi_exact", "rel_error_model", "rel_error_paper"]).round(5)

# %% [markdown]
# ## Table 3: tip mass and rotary inertia, both bases

# %%
t3 = table("table3")
t3[t3["mode"] <= 3].pivot_table(index="inertia_ratio", columns="mode",
                                values=["rel_error_paper_basis", "rel_error_legendre_basis", "rel_error_paper"]).round(5)

# %% [markdown]
# ## Table 4: one blade, stationary and rotating

# %%
table("table4").T

# %% [markdown]
# ## Fig. 7: the spinning tip-disk cantilever (exact lines, model markers)

# %%
f7 = table("fig7")
fig, ax = plt.subplots(figsize=(8, 5))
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
fig, ax = plt.subplots(figsize=(8, 5))
for (fam, mode), g in camp.groupby(["family", "mode"]):
    ax.plot(g.speed_rpm, g.frequency_hz, "-" if fam == "forward" else "--", label=f"{fam} {mode}")
rpm = camp.speed_rpm.drop_duplicates()
ax.plot(rpm, rpm / 60.0, "k:", label="1X")
ax.plot(crit.speed_rpm, crit.frequency_hz, "ko", label="critical speeds")
ax.set(xlabel="speed [rpm]", ylabel="whirl frequency [Hz]", title="Campbell diagram")
ax.legend(fontsize="small")
fig.tight_layout()
crit

# %%
modes = table("system_modes")
modes[modes.kind == "shaft bending"][["speed_rpm", "frequency_hz", "family", "whirl", "shaft_share",
                                      "log_decrement"]].round(4)

# %% [markdown]
# ## Fig. 6: unbalance response at the tabulated bearing

# %%
unb = table("unbalance_response")
fig, ax = plt.subplots(figsize=(8, 4))
ax.semilogy(unb.speed_rpm, unb.u_amplitude, label="u")
ax.semilogy(unb.speed_rpm, unb.v_amplitude, "--", label="v")
ax.set(xlabel="speed [rpm]", ylabel="amplitude [m]", title=f"Fig. 6: bearing {unb.station.iloc[0]}")
ax.legend()
fig.tight_layout()

# %% [markdown]
# Run as a plain script (`TIPRUB_RUN_DIR=... python notebooks/modal_report.py`), the figures are also
# saved as PNG files into `<run dir>/report/`.

# %%
save_figures(RUN_DIR, "modal_figure")
