"""The README's sweep, ``python -m pipeline -m clearance=1,2,5,12`` (both stages), under the basic
launcher (one job after the other in one process), under fork (the default: a job per core, each forked
from the sweep's process) and under joblib (a job per core, each worker a fresh interpreter),
interleaved, each twice, into fresh sweep directories; the best wall time of each and its ratio to the
basic launcher's (README, "Performance"; issue 14; not a test). Run on otherwise idle cores:

    python benchmarks/sweep_launchers.py [--study] [overrides ...]

``--study``: the 21-job clearance study (``+experiment=clearance_study``) instead of the 4-job sweep."""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LAUNCHERS = {"basic": ["hydra/launcher=basic"], "fork": ["hydra/launcher=fork"], "joblib": ["hydra/launcher=joblib"]}


def sweep(grid: list[str], launcher: list[str], out: Path, extra: list[str]) -> float:
    """Wall time [s] of the sweep ``grid`` into ``out``."""
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "pipeline", "-m", *grid, *extra, *launcher,
                    f"hydra.sweep.dir={out}"], cwd=ROOT, check=True, capture_output=True)
    return time.perf_counter() - t0


def main() -> None:
    study = "--study" in sys.argv[1:]
    extra = [a for a in sys.argv[1:] if a != "--study"]
    grid, label = (["+experiment=clearance_study"], "21-job study") if study else (["clearance=1,2,5,12"],
                                                                                   "4-job sweep")
    walls: dict[str, list[float]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for attempt in range(2):
            for name, launcher in LAUNCHERS.items():
                walls.setdefault(name, []).append(sweep(grid, launcher, Path(tmp) / f"{name}{attempt}", extra))
                print(f"{name}: {walls[name][-1]:.1f} s", flush=True)
    basic = min(walls["basic"])
    print(f"{label}, best of two: " + ", ".join(
        f"{name} {min(w):.1f} s ({basic / min(w):.2f}x)" for name, w in walls.items()))


if __name__ == "__main__":
    main()
