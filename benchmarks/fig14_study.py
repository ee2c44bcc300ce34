"""Does the effective stiffness of Fig. 14 have an interior maximum? (a study, not a test)

The paper (Section 8.1) finds the effective stiffness, contact load / (peak disk movement - tip
clearance), peaking at clearance / R = 0.013 (2 cm). Our default model falls monotonically there.
This script runs the air-gap clearance sweep for model variants that could plausibly move the
balance between the buckling-capped load and the overshoot (contact law and stiffness, spin
equation, run-down law, supports, converged discretisation) and prints, per variant, the
effective stiffness at each clearance and the clearance ratio of its interior maximum
(`pipeline.aggregate.stiffness_peak`, the same parabola as the sweep tables; '-' = none).

Run: OPENBLAS_NUM_THREADS=1 python benchmarks/fig14_study.py [processes]   (about 3 min on 2 cores)"""

from __future__ import annotations

import os
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd
from hydra import compose, initialize_config_dir

from pipeline.aggregate import stiffness_peak
from pipeline.stages.transient import simulate, summary_row

CONF = Path(__file__).resolve().parents[1] / "conf"
CLEARANCES_CM = (0.5, 1.0, 2.0, 4.0, 5.0, 7.0)
VARIANTS = {
    "default (converged model, linear penalty 1 GN/m)": [],
    "softer contact 0.3 GN/m": ["rub.case_stiffness=3e8"],
    "softer contact 0.1 GN/m": ["rub.case_stiffness=1e8"],
    "Hertz 1.6e10 N/m^1.5": ["rub.case_exponent=1.5", "rub.case_stiffness=1.6e10"],
    "anisotropic squeeze film": ["bearing=squeeze_film"],
    "without the spin reaction": ["speed.spin_reaction=false"],
    "constant 3000 rpm": ["speed=constant"],
    "undamped bearings": ["bearing=rolling_element"],
    "the paper's model (+experiment=paper)": ["+experiment=paper"],
}


def job(args: tuple[str, float]) -> dict:
    """One air-gap transient; returns the variant, clearance [m], peak load [N], peak movement [m]."""
    label, clearance_cm = args
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        cfg = compose(config_name="config",
                      overrides=["stage=transient", "rub=air_gap", f"clearance={clearance_cm}", *VARIANTS[label]])
    sim = simulate(cfg, progress=False)
    s = summary_row(sim.summary())
    return {"variant": label, "clearance": clearance_cm / 100, "status": s["status"],
            "peak_contact_load": s["peak_contact_load"], "peak_disk_radial": s["peak_disk_radial"],
            "tip_radius": sim.rotor.blades.tip_radius}


def main(processes: int) -> pd.DataFrame:
    tasks = [(v, c) for v in VARIANTS for c in CLEARANCES_CM]
    with ProcessPoolExecutor(processes) as ex:
        rows = pd.DataFrame(list(ex.map(job, tasks)))
    beyond = rows.peak_disk_radial - rows.clearance
    rows["effective_stiffness"] = np.where(beyond > 0, rows.peak_contact_load / beyond.where(beyond > 0), np.nan)
    rows["clearance_ratio"] = rows.clearance / rows.tip_radius
    head = " | ".join(f"{c:4.1f} cm" for c in CLEARANCES_CM)
    print(f"effective stiffness [MN/m] at clearance:   {head} | interior max (clearance/R)")
    for label, d in rows.groupby("variant", sort=False):
        k = " | ".join(f"{v / 1e6:7.0f}" if s == "ok" else f"{s[:7]:>7s}"
                       for v, s in zip(d.effective_stiffness, d.status))
        peak = stiffness_peak(d[d.status == "ok"])
        print(f"  {label:38s} {k} | {'-' if np.isnan(peak) else f'{peak:.4f}'}")
    return rows


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else (os.cpu_count() or 1))
