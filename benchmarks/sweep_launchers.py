"""The README's sweep, ``python -m pipeline -m clearance=1,2,5,12`` (both stages), under the basic
launcher (one job after the other in one process), under fork (the default: a job per core, each forked
from the sweep's process) and under joblib (a job per core, each worker a fresh interpreter),
interleaved, each twice, into fresh sweep directories; the best wall time of each and its ratio to the
basic launcher's (README, "Performance"; issue 14; not a test). Run on otherwise idle cores:

    python benchmarks/sweep_launchers.py [--study] [overrides ...]

``--study``: the 21-job clearance study (``+experiment=clearance_study``) instead of the 4-job sweep.
``--baseline DIR``: also the basic launcher of another checkout (e.g. ``git worktree add /tmp/old c7332dc``,
the tree issue 14 was measured on), in the same run, interleaved with the others."""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LAUNCHERS = {"basic": ["hydra/launcher=basic"], "fork": ["hydra/launcher=fork"], "joblib": ["hydra/launcher=joblib"]}


def sweep(grid: list[str], launcher: list[str], out: Path, extra: list[str], tree: Path = ROOT) -> float:
    """Wall time [s] of the sweep ``grid`` of the checkout ``tree`` into ``out``."""
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "pipeline", "-m", *grid, *extra, *launcher,
                    f"hydra.sweep.dir={out}"], cwd=tree, check=True, capture_output=True)
    return time.perf_counter() - t0


def main() -> None:
    args = sys.argv[1:]
    study = "--study" in args
    baseline = Path(args[args.index("--baseline") + 1]) if "--baseline" in args else None
    extra = [a for i, a in enumerate(args) if a not in ("--study", "--baseline")
             and (i == 0 or args[i - 1] != "--baseline")]
    grid, label = (["+experiment=clearance_study"], "21-job study") if study else (["clearance=1,2,5,12"],
                                                                                   "4-job sweep")
    runs = {name: (launcher, ROOT) for name, launcher in LAUNCHERS.items()}
    if baseline is not None:
        runs[f"basic of {baseline}"] = (["hydra/launcher=basic"], baseline)
    walls: dict[str, list[float]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for attempt in range(2):
            for i, (name, (launcher, tree)) in enumerate(runs.items()):
                out = Path(tmp) / f"{i}-{attempt}"
                walls.setdefault(name, []).append(sweep(grid, launcher, out, extra, tree))
                print(f"{name}: {walls[name][-1]:.1f} s", flush=True)
    basic = min(walls["basic"])
    print(f"{label}, best of two: " + ", ".join(
        f"{name} {min(w):.1f} s ({basic / min(w):.2f}x)" for name, w in walls.items()))
    if baseline is not None:
        old = min(walls[f"basic of {baseline}"])
        print("against the baseline's basic launcher: " + ", ".join(
            f"{name} {old / min(walls[name]):.2f}x" for name in LAUNCHERS))


if __name__ == "__main__":
    main()
