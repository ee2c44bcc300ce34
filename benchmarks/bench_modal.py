"""Benchmark: assemble the bladed rotor (28 blades x 3 modes, 6 shaft modes) and solve its
eigenproblem at one speed. Run: python benchmarks/bench_modal.py  (prints seconds; not a test)."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
from hydra import compose, initialize_config_dir

from pipeline.build import bladed_rotor, discretisation_from, rotor_from
from solvers import modal

CONF = Path(__file__).resolve().parents[1] / "conf"


def main(repeats: int = 5) -> None:
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        cfg = compose(config_name="config", overrides=["model.blade_modes=3", "model.shaft_modes=6"])
    rotor, disc = rotor_from(cfg), discretisation_from(cfg)
    speed = 100 * np.pi
    for angles in ("frozen", "coleman"):
        times = {"assemble": [], "eigen": []}
        for _ in range(repeats):
            t0 = time.perf_counter()
            model = bladed_rotor(rotor, disc).linear_model(angles)
            t1 = time.perf_counter()
            ms = modal.modes(model, speed)
            t2 = time.perf_counter()
            times["assemble"].append(t1 - t0)
            times["eigen"].append(t2 - t1)
        a, e = np.median(times["assemble"]), np.median(times["eigen"])
        print(f"{angles:8s} dofs={model.size:4d}  assemble {a:.3f} s  eigen {e:.3f} s  total {a + e:.3f} s"
              f"  (first mode {ms.frequency[0]:.3f} Hz)")


if __name__ == "__main__":
    main()
