"""Write the reference values of the refactor check (tests/test_refactor_reference.py).

Run once on the code *before* the refactor of issue 12 (commit c7332dc), from any directory:

    git worktree add /tmp/base c7332dc
    python tests/reference/make_pre_refactor.py /tmp/base

It runs the pipeline of that checkout through its command line (so it needs no knowledge of the
checkout's Python API) with the config keys of that time, and stores small extracts of the tables in
``tests/reference/pre_refactor/<case>.json``: the cases, their overrides (old keys) and, per table,
its columns (long tables thinned to every k-th row, see ``THIN``). The test maps the old keys to the
new ones with ``pipeline.schema.RENAMED`` and compares.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import pandas as pd

HERE = Path(__file__).resolve().parent / "pre_refactor"

#: case -> (mode, overrides, tables to keep); 'run' is a single job, 'sweep' a multirun
CASES: dict[str, tuple[str, list[str], tuple[str, ...]]] = {
    "modal": ("run", ["stage=modal"], ("table2", "table3", "fig7", "table4", "convergence", "system_modes",
                                        "campbell", "campbell_all", "critical_speeds", "unbalance_response")),
    "stability": ("run", ["stage=stability", "bearing=rolling_element", "stability.speed_points=21",
                          "stability.parametric.speed_points=21"], ("stability_map", "boundaries", "parametric")),
    "transient_start": ("run", ["stage=transient", "transient.duration=0.05"], ("timeseries",)),
    "transient_contact_start": ("run", ["stage=transient", "clearance=0.5", "transient.duration=0.05"],
                                ("timeseries", "events")),
    "transient_default": ("run", ["stage=transient"], ("summary",)),
    "sweep": ("sweep", ["stage=transient", "clearance=1,2,5", "transient.duration=0.4"],
              ("sweep_summary", "fig13", "fig14", "fig15", "effective_stiffness")),
}

#: the kernel's other code paths: summary and the first samples of each
PATHS: dict[str, list[str]] = {
    "cutting": ["rub=filler_20", "rub.filler_stiffness=2e8", "transient.duration=0.15"],
    "spin_reaction": ["transient.spin_reaction=true", "transient.duration=0.2"],
    "table_speed": ["transient.speed_profile=table", "transient.duration=0.2"],
    "exponential": ["transient.speed_profile=exponential", "transient.duration=0.2"],
    "deceleration": ["transient.speed_profile=constant_deceleration", "transient.duration=0.2"],
    "rk6": ["transient.method=rk6", "transient.duration=0.1"],
    "remove_blade": ["transient.remove_blade=true", "transient.duration=0.2"],
    "bearing_failure": ["clearance=100", "bearing.b3.capacity=1e5", "transient.duration=0.1"],
    "hertz": ["transient.penalty_exponent=1.5", "transient.penalty_stiffness=1.6e10", "clearance=2",
              "transient.duration=0.2"],
    "contact_damping": ["transient.penalty_damping=1e4", "clearance=2", "transient.duration=0.2"],
    "full_rub": ["+experiment=full_rub", "transient.duration=0.3"],
    "spin_softening": ["model.spin_softening=true", "transient.duration=0.1"],
    "diverged": ["clearance=100", "transient.divergence_limit=0.02", "transient.duration=0.3"],
    "legendre": ["model.shaft_basis=legendre", "model.shaft_modes=8", "transient.duration=0.1"],
    "filler_friction": ["rub=filler_10", "clearance=2", "transient.stribeck_velocity=2.0",
                        "transient.friction_velocity=0.05", "transient.duration=0.2"],
}
for _name, _over in PATHS.items():
    CASES[f"path_{_name}"] = ("run", ["stage=transient", *_over], ("summary", "timeseries"))

#: tables thinned to every k-th row (the others are kept whole)
THIN = {"campbell_all": 7, "unbalance_response": 10, "stability_map": 4, "timeseries": 10}
#: timeseries columns kept (the per-blade columns of blades 1, 8, 15, 22 stand for the 28)
SERIES = ["time", "speed_rpm", "theta", "disk_u", "disk_v", "disk_radial", "total_contact_load", "contact_count",
          "friction_torque", "plough_torque", *[f"{k}_{j}" for k in ("tip_load", "tip_deflection")
                                                 for j in (1, 8, 15, 22)],
          "bearing_load_b1", "bearing_load_b2", "bearing_load_b3", "bearing_v_b3"]


def run_case(checkout: Path, mode: str, overrides: list[str], out: Path) -> Path:
    """Run the case in ``checkout`` into ``out``; the job (or sweep) directory."""
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "PYTHONPATH": str(checkout)}
    key = "hydra.sweep.dir" if mode == "sweep" else "hydra.run.dir"
    cmd = [sys.executable, "-m", "pipeline", *(["-m"] if mode == "sweep" else []), *overrides, f"{key}={out}"]
    subprocess.run(cmd, cwd=checkout, env=env, check=True, capture_output=True, timeout=1800)
    return out


def extract(name: str, path: Path) -> dict:
    df = pd.read_parquet(path)
    if name == "timeseries":
        df = df[[c for c in SERIES if c in df.columns]]
    df = df.iloc[:: THIN.get(name, 1)]
    return {c: df[c].tolist() for c in df.columns}


def main(checkout: str) -> None:
    checkout = Path(checkout).resolve()
    commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=checkout, capture_output=True, text=True).stdout.strip()
    HERE.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for case, (mode, overrides, tables) in CASES.items():
            out = run_case(checkout, mode, overrides, Path(tmp) / case)
            data = {"commit": commit, "mode": mode, "overrides": overrides,
                    "tables": {t: extract(t, out / f"{t}.parquet") for t in tables}}
            (HERE / f"{case}.json").write_text(json.dumps(data))
            print(case, "done", flush=True)


if __name__ == "__main__":
    main(sys.argv[1])
