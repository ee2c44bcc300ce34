"""The modal stage's wall time with the BLAS library's default thread count against tiprub's setting
(one thread, pipeline/blas.py), side by side in one run (README, "Faults, resume, provenance"; issue 17;
not a test). Each is a fresh command-line process (the thread count is fixed when numpy loads),
interleaved, twice; the best of each and their ratio.

Run:
    python benchmarks/blas_threads.py"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from pipeline.blas import THREAD_VARIABLES

ROOT = Path(__file__).resolve().parents[1]


def modal_stage(threads: str | None, out: Path) -> float:
    """Wall time [s] of ``python -m pipeline stage=modal`` with OPENBLAS_NUM_THREADS=threads (None: unset,
    tiprub's default)."""
    env = {k: v for k, v in os.environ.items() if k not in THREAD_VARIABLES}
    if threads is not None:
        env["OPENBLAS_NUM_THREADS"] = threads
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "pipeline", "stage=modal", f"hydra.run.dir={out}"], cwd=ROOT, env=env,
                   check=True, capture_output=True)
    return time.perf_counter() - t0


def main() -> None:
    cores = str(os.cpu_count() or 1)
    cases = {f"library default ({cores} threads, one per core)": cores, "tiprub's setting (1 thread)": None}
    walls: dict[str, list[float]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for attempt in range(2):
            for name, threads in cases.items():
                walls.setdefault(name, []).append(modal_stage(threads, Path(tmp) / f"{attempt}{threads}"))
                print(f"{name}: {walls[name][-1]:.1f} s", flush=True)
    default, ours = (min(w) for w in walls.values())
    print(f"modal stage: {default:.1f} s with the library default, {ours:.1f} s with tiprub's setting "
          f"({default / ours:.1f}x)")


if __name__ == "__main__":
    main()
