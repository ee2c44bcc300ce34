"""The README's sweep, ``python -m pipeline -m clearance=1,2,5,12`` (both stages), under the basic
launcher (one job after the other in one process) and under joblib (a job per core), interleaved,
each twice, into fresh sweep directories; the best wall time of each and their ratio (README,
"Sweeps"; issue 14; not a test). Run on otherwise idle cores:

    python benchmarks/sweep_launchers.py [overrides ...]"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LAUNCHERS = {"basic": [], "joblib": ["hydra/launcher=joblib"]}


def sweep(launcher: list[str], out: Path, extra: list[str]) -> float:
    """Wall time [s] of the README's 4-job sweep into ``out``."""
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "pipeline", "-m", "clearance=1,2,5,12", *extra, *launcher,
                    f"hydra.sweep.dir={out}"], cwd=ROOT, check=True, capture_output=True)
    return time.perf_counter() - t0


def main() -> None:
    extra = sys.argv[1:]
    walls: dict[str, list[float]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for attempt in range(2):
            for name, launcher in LAUNCHERS.items():
                walls.setdefault(name, []).append(sweep(launcher, Path(tmp) / f"{name}{attempt}", extra))
                print(f"{name}: {walls[name][-1]:.1f} s", flush=True)
    basic, joblib = min(walls["basic"]), min(walls["joblib"])
    print(f"4-job sweep: basic {basic:.1f} s, joblib {joblib:.1f} s ({basic / joblib:.2f}x)")


if __name__ == "__main__":
    main()
