"""Helpers of the report notebooks (notebooks/*.py): which directory to read, and saving figures."""

from __future__ import annotations

import os
import sys
from glob import glob
from pathlib import Path

#: notebook -> (environment variable, file the directory must hold, what it is)
REPORTS = {
    "transient": ("TIPRUB_RUN_DIR", "timeseries.parquet", "a transient run directory"),
    "modal": ("TIPRUB_RUN_DIR", "table2.parquet", "a run directory of the modal stage"),
    "stability": ("TIPRUB_RUN_DIR", "stability_map.parquet", "a run directory of the stability stage"),
    "sweep": ("TIPRUB_SWEEP_DIR", "sweep_summary.parquet", "a sweep directory"),
}


def report_dir(kind: str) -> Path:
    """The directory a report reads: ``$TIPRUB_RUN_DIR`` / ``$TIPRUB_SWEEP_DIR``, else the run or sweep
    under outputs/ whose marker file was written last; SystemExit naming the variable if the
    directory does not hold it."""
    env, marker, what = REPORTS[kind]
    patterns = [f"outputs/sweeps/*/{marker}"] if kind == "sweep" else [f"outputs/runs/*/{marker}",
                                                                      f"outputs/sweeps/*/*/{marker}"]
    candidates = [p for pattern in patterns for p in glob(pattern)]
    newest = max(candidates, key=os.path.getmtime) if candidates else None
    path = Path(os.environ.get(env) or (Path(newest).parent if newest else "."))
    print(f"{kind} report of", path)
    if not (path / marker).exists():
        others = sorted({e for k, (e, _, _) in REPORTS.items() if e != env})
        raise SystemExit(f"{path} holds no {marker}: set {env} to {what} ({', '.join(others)} is for the other "
                         "reports)")
    return path


def save_figures(directory: Path, prefix: str = "figure") -> Path | None:
    """Outside Jupyter (run as a script), save every open matplotlib figure as
    ``<directory>/report/<prefix>_<n>.png``; returns the folder, or None inside a kernel."""
    if "ipykernel" in sys.modules:
        return None
    import matplotlib.pyplot as plt

    out = Path(directory) / "report"
    out.mkdir(exist_ok=True)
    for number in plt.get_fignums():
        plt.figure(number).savefig(out / f"{prefix}_{number}.png", dpi=110)
    print("figures saved in", out)
    return out
