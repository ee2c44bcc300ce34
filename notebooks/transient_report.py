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
from scipy.signal import spectrogram

from pipeline.io.tables import read_units
from pipeline.report import report_dir, save_figures, show

plt.close("all")  # a fresh report: only this notebook's figures are saved below

RUN_DIR = report_dir("transient")

# %%
ts = pd.read_parquet(RUN_DIR / "timeseries.parquet")
events = pd.read_parquet(RUN_DIR / "events.parquet")
summary = pd.read_parquet(RUN_DIR / "summary.parquet").iloc[0]
status = json.loads((RUN_DIR / "status.json").read_text())
units = read_units(RUN_DIR / "timeseries.parquet")
summary_units = read_units(RUN_DIR / "summary.parquet")


def read_unit(column: str) -> str:
    return summary_units.get(column, "")
show(pd.Series(status).astype(str).to_frame("status.json"), "Status")
show(summary.to_frame("value").assign(unit=[read_unit(k) for k in summary.index]), "Summary (SI units)")

# %%
fig, ax = plt.subplots(3, 1, figsize=(9, 8), sharex=True, num="disk_movement_contact_load_speed")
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
fig, ax = plt.subplots(1, 2, figsize=(11, 5), num="orbit_and_tip_loads")
ax[0].plot(ts.disk_u * 100, ts.disk_v * 100, lw=0.6, label="disk centre")
ring = np.linspace(0, 2 * np.pi, 361)
ax[0].plot(summary.clearance * 100 * np.cos(ring), summary.clearance * 100 * np.sin(ring), "r--", lw=0.8,
           label=f"clearance {summary.clearance * 100:g} cm")
ax[0].set(aspect="equal", xlabel="u [cm]", ylabel="v [cm]", title="disk-centre orbit (Fig. 12)")
ax[0].legend(loc="upper right", fontsize="small")
tips = ts[[c for c in ts.columns if c.startswith("tip_load_")]].to_numpy() / 1e6
im = ax[1].imshow(tips.T, aspect="auto", origin="lower", extent=[ts.time.iloc[0], ts.time.iloc[-1], 1, tips.shape[1]])
ax[1].set(xlabel="time [s]", ylabel="blade", title="tip load [MN]")
fig.colorbar(im, ax=ax[1])
fig.tight_layout()

# %% [markdown]
# Fig. 8: the vertical response v at bearing 3 against speed, and the bearing loads.

# %%
fig, ax = plt.subplots(1, 2, figsize=(11, 4), num="bearing3_response_fig8_and_bearing_loads")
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
# The windows (80 ms) start at the beginning of the run (the record is padded before t = 0), so the
# impact after the loss is in the first ones. Beside it, the same spectra as orders of the speed
# against the speed (an order-tracking map of the run-down): 1X and its harmonics are horizontal lines.

# %%
z = (ts.disk_u + 1j * ts.disk_v).to_numpy()
dt = float(ts.time.iloc[1] - ts.time.iloc[0])
nper = int(min(max(16, len(z) // 4), max(16, round(0.08 / dt))))
padded = np.concatenate([np.zeros(nper // 2, dtype=complex), z])
f, t_mid, sxx = spectrogram(padded, fs=1.0 / dt, nperseg=nper, noverlap=7 * nper // 8, nfft=4 * nper,
                            return_onesided=False, mode="magnitude")
t_mid = t_mid - (nper // 2) * dt + float(ts.time.iloc[0])
order = np.argsort(f)
level = 20 * np.log10(sxx[order] + 1e-12)
fig, ax = plt.subplots(1, 2, figsize=(13, 4.5), num="full_spectrum_and_order_map")
mesh = ax[0].pcolormesh(t_mid, f[order], level, shading="auto", cmap="viridis", vmin=level.max() - 60)
ax[0].plot(ts.time, ts.speed_rpm / 60.0, "w--", lw=0.8, label="+1X (forward)")
ax[0].plot(ts.time, -ts.speed_rpm / 60.0, "w:", lw=0.8, label="-1X (backward)")
ax[0].set(xlabel="time [s]", ylabel="whirl frequency [Hz]", ylim=(-150, 150), title="full spectrum of u + iv")
ax[0].legend(loc="upper right", fontsize="small")
fig.colorbar(mesh, ax=ax[0], label="dB re 1 m")
rev_hz = np.interp(t_mid, ts.time, ts.speed_rpm) / 60.0  # the speed at each window's centre [rev/s]
orders = np.linspace(-4, 4, 321)
amap = np.array([np.interp(orders * r, f[order], col, left=np.nan, right=np.nan) for r, col in
                 zip(rev_hz, level.T, strict=True)]).T
mesh = ax[1].pcolormesh(rev_hz * 60.0, orders, amap, shading="auto", cmap="viridis", vmin=level.max() - 60)
ax[1].set(xlabel="speed [rpm]", ylabel="order (whirl frequency / speed)", title="order map of the run-down")
ax[1].invert_xaxis()
fig.colorbar(mesh, ax=ax[1], label="dB re 1 m")
fig.tight_layout()

# %%
show(events.groupby("kind").size().to_frame("count"), "Events by kind")
show(events.head(20), "The first 20 events (time [s], blade numbered from 1)")


# %% [markdown]
# Run as a plain script (`TIPRUB_RUN_DIR=... python notebooks/transient_report.py`), the figures are also saved as
# PNG files into `<run dir>/report/`.

# %%
save_figures(RUN_DIR, "transient")
