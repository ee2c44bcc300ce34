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


def show(table, title: str) -> None:
    """A table with its title: displayed in Jupyter, printed in full as text when run as a script (where
    a cell's last expression shows nothing)."""
    if "ipykernel" in sys.modules:
        from IPython.display import Markdown, display

        display(Markdown(f"**{title}**"), table)
        return
    import pandas as pd

    text = table.to_string() if isinstance(table, (pd.DataFrame, pd.Series)) else str(table)
    print(f"\n{title}\n{text}")


def save_figures(directory: Path, prefix: str = "figure") -> Path | None:
    """Outside Jupyter (run as a script), save every open matplotlib figure as
    ``<directory>/report/<prefix>_<label>.png``, the label being the name the figure was made with
    (``plt.subplots(num="campbell_diagram")``, its number if it has none); returns the folder, or None
    inside a kernel."""
    if "ipykernel" in sys.modules:
        return None
    import matplotlib.pyplot as plt

    out = Path(directory) / "report"
    out.mkdir(exist_ok=True)
    for number in plt.get_fignums():
        figure = plt.figure(number)
        name = figure.get_label() or str(number)
        figure.savefig(out / f"{prefix}_{name}.png", dpi=110)
    print("figures saved in", out, ":", ", ".join(f"{prefix}_{plt.figure(n).get_label() or n}.png"
                                                   for n in plt.get_fignums()))
    return out
