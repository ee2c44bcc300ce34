# %% [markdown]
# # Blade-loss transient: one run
# Reads a job directory written by `python -m pipeline stage=transient ...` (Parquet tables) and
# shows the time series, the disk orbit (Fig. 12), the tip loads and the events.
# Set `TIPRUB_RUN_DIR` (default: the newest `outputs/runs/*` holding a `timeseries.parquet`).
# Open as a notebook with `jupytext --to ipynb notebooks/transient_report.py`.

# %%
import json

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pyarrow.parquet as pq
from scipy.signal import spectrogram

from pipeline.report import report_dir, save_figures

plt.close("all")  # a fresh report: only this notebook's figures are saved below

RUN_DIR = report_dir("transient")

# %%
ts = pd.read_parquet(RUN_DIR / "timeseries.parquet")
events = pd.read_parquet(RUN_DIR / "events.parquet")
summary = pd.read_parquet(RUN_DIR / "summary.parquet").iloc[0]
status = json.loads((RUN_DIR / "status.json").read_text())
units = {f.name: (f.metadata or {}).get(b"unit", b"").decode() for f in pq.read_schema(RUN_DIR / "timeseries.parquet")}
print(status)
summary.to_frame("value")

# %%
fig, ax = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
ax[0].plot(ts.time, ts.disk_radial * 100)
ax[0].axhline(summary.clearance * 100, color="r", ls="--", label="clearance")
ax[0].set_ylabel("disk radial [cm]")
ax[0].legend()
ax[1].plot(ts.time, ts.total_contact_load / 1e6)
ax[1].set_ylabel("total contact load [MN]")
ax[2].plot(ts.time, ts.speed_rpm)
ax[2].set(ylabel=f"speed [{units['speed_rpm']}]", xlabel="time [s]")
fig.tight_layout()

# %%
fig, ax = plt.subplots(1, 2, figsize=(11, 5))
ax[0].plot(ts.disk_u * 100, ts.disk_v * 100, lw=0.6)
ax[0].set(aspect="equal", xlabel="u [cm]", ylabel="v [cm]", title="disk-centre orbit (Fig. 12)")
tips = ts[[c for c in ts.columns if c.startswith("tip_load_")]].to_numpy() / 1e6
im = ax[1].imshow(tips.T, aspect="auto", origin="lower", extent=[ts.time.iloc[0], ts.time.iloc[-1], 1, tips.shape[1]])
ax[1].set(xlabel="time [s]", ylabel="blade", title="tip load [MN]")
fig.colorbar(im, ax=ax[1])
fig.tight_layout()

# %% [markdown]
# Fig. 8: the vertical response v at bearing 3 against speed, and the bearing loads.

# %%
fig, ax = plt.subplots(1, 2, figsize=(11, 4))
ax[0].plot(ts.speed_rpm, ts.bearing_v_b3 * 1000, lw=0.6)
ax[0].set(xlabel="speed [rpm]", ylabel="v at bearing 3 [mm]", title="Fig. 8: bearing 3, vertical")
ax[0].invert_xaxis()
for c in [c for c in ts.columns if c.startswith("bearing_load_")]:
    ax[1].plot(ts.time, ts[c] / 1e6, label=c.removeprefix("bearing_load_"))
ax[1].set(xlabel="time [s]", ylabel="bearing load [MN]")
ax[1].legend()
fig.tight_layout()

# %% [markdown]
# Full spectrum of the disk-centre whirl during the run: the spectrogram of z = u + iv separates
# forward whirl (positive frequencies) from backward whirl (negative), with the 1X line of the
# falling speed. A hard rub shows as backward whirl and harmonics; a free run-down as 1X forward.

# %%
z = (ts.disk_u + 1j * ts.disk_v).to_numpy()
fs = 1.0 / float(ts.time.iloc[1] - ts.time.iloc[0])
nper = min(1024, max(16, len(z) // 4))
f, t_mid, sxx = spectrogram(z, fs=fs, nperseg=nper, noverlap=7 * nper // 8, return_onesided=False, mode="magnitude")
order = np.argsort(f)
level = 20 * np.log10(sxx[order] + 1e-12)
fig, ax = plt.subplots(figsize=(9, 4.5))
mesh = ax.pcolormesh(t_mid, f[order], level, shading="auto", cmap="viridis", vmin=level.max() - 60)
ax.plot(ts.time, ts.speed_rpm / 60.0, "w--", lw=0.8, label="+1X (forward)")
ax.plot(ts.time, -ts.speed_rpm / 60.0, "w:", lw=0.8, label="-1X (backward)")
ax.set(xlabel="time [s]", ylabel="whirl frequency [Hz]", ylim=(-150, 150), title="full spectrum of u + iv")
ax.legend(loc="upper right", fontsize="small")
fig.colorbar(mesh, ax=ax, label="dB re 1 m")
fig.tight_layout()

# %%
events.groupby("kind").size().to_frame("count")

# %%
events.head(20)


# %% [markdown]
# Run as a plain script (`TIPRUB_RUN_DIR=... python notebooks/transient_report.py`), the figures are also saved as
# PNG files into `<run dir>/report/`.

# %%
save_figures(RUN_DIR, "figure")
