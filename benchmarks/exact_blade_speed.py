"""The exact blade's cost against the modal blade's, side by side in one run (README, "Two blade
models"; not a test): the 5 cm default case over its first 0.05 s (the first contact included; or the
seconds given), each model twice, interleaved, the ceiling chosen for each (error-controlled: modal 61 us,
exact 52 us off the case and 5.9 us while a tip touches it), and the exact blade under the central-difference
rule (``integrator=cd``: 6 us, 18 us off the case over 1.2 s); the best wall time per simulated second of
each, the set-up included, and the exact blade's ratios to the modal one.

Run:
    OPENBLAS_NUM_THREADS=1 python benchmarks/exact_blade_speed.py [seconds, default 0.05]"""

from __future__ import annotations

import sys
import time

from convergence_table import config

from pipeline.stages.transient import simulate

MODELS = (("modal", []), ("exact", ["model.blade_model=exact"]),
          ("exact, cd", ["model.blade_model=exact", "integrator=cd"]))


def main(duration: float = 0.05) -> None:
    for _, over in MODELS:  # compile (or load) both kernels first
        simulate(config([*over, "transient.duration=0.002"]), progress=False)
    walls: dict[str, list[float]] = {}
    for _ in range(2):
        for name, over in MODELS:
            t0 = time.perf_counter()
            sim = simulate(config([*over, f"transient.duration={duration}"]), progress=False)
            walls.setdefault(name, []).append((time.perf_counter() - t0) / duration)
            print(f"{name}: step {sim.result.step.step:.3g} s, {walls[name][-1]:.1f} s per simulated s", flush=True)
    modal = min(walls["modal"])
    for name in ("exact", "exact, cd"):
        best = min(walls[name])
        print(f"modal {modal:.2f} s/s, {name} {best:.1f} s/s: the exact blade costs {best / modal:.1f}x")


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 0.05)
