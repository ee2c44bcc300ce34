"""The exact blade's cost against the modal blade's, side by side in one run (README, "Two blade
models"; not a test): the 5 cm default case over its first 0.05 s (the first contact included), each
model twice, interleaved, the step chosen for each (modal 15 us, exact 5 us); the best wall time per
simulated second of each and their ratio.

Run:
    OPENBLAS_NUM_THREADS=1 python benchmarks/exact_blade_speed.py"""

from __future__ import annotations

import time

from convergence_table import config

from pipeline.stages.transient import simulate

MODELS = (("modal", []), ("exact", ["model.blade_model=exact"]))


def main() -> None:
    for _, over in MODELS:  # compile (or load) both kernels first
        simulate(config([*over, "transient.duration=0.002"]), progress=False)
    walls: dict[str, list[float]] = {}
    for _ in range(2):
        for name, over in MODELS:
            t0 = time.perf_counter()
            sim = simulate(config([*over, "transient.duration=0.05"]), progress=False)
            walls.setdefault(name, []).append((time.perf_counter() - t0) / 0.05)
            print(f"{name}: step {sim.result.step.step:.3g} s, {walls[name][-1]:.1f} s per simulated s", flush=True)
    modal, exact = min(walls["modal"]), min(walls["exact"])
    print(f"modal {modal:.1f} s/s, exact {exact:.1f} s/s: the exact blade costs {exact / modal:.1f}x")


if __name__ == "__main__":
    main()
