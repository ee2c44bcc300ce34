"""The convergence table of the default model (docs/paper-notes.md, "Convergence"; not a test).

The 5 cm blade-loss run-down on the default config (or on the config the arguments give, e.g.
``+experiment=paper``), then with each numerical setting doubled or halved in turn: the shaft functions
m, the blade functions n (a Ritz blade, ``model.blade_cutoff_hz``: its cut-off doubled, and its n functions
unreduced), and the time step (half the automatically chosen one). Per row: the peak
disk-centre movement, the peak total contact load, the first contact's time and duration, the step,
and each number's change against the first row. Jobs run in parallel processes (2 by default).

Run: OPENBLAS_NUM_THREADS=1 python benchmarks/convergence_table.py [overrides ...] [--jobs N]"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from hydra import compose, initialize_config_dir
from joblib import Parallel, delayed

from pipeline.stages.transient import simulate

CONF = Path(__file__).resolve().parents[1] / "conf"
COLUMNS = ("peak_disk_radial", "peak_contact_load", "first_contact_time", "first_contact_duration")


def config(overrides: list[str]):
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        return compose(config_name="config", overrides=["stage=transient", "clearance=5", *overrides])


def measure(label: str, overrides: list[str]) -> dict:
    """One run's headline numbers and its wall time [s]."""
    t0 = time.perf_counter()
    sim = simulate(config(overrides), progress=False)
    s = sim.summary()
    return {"label": label, "status": sim.result.status, "step": sim.result.step.step,
            "peak_disk_radial": s.disk_radial.value, "peak_contact_load": s.contact_load.value,
            "first_contact_time": s.first_contact_time, "first_contact_duration": s.first_contact_duration,
            "wall": time.perf_counter() - t0}


def variants(base: list[str]) -> list[tuple[str, list[str]]]:
    """The base and each setting changed in turn."""
    cfg = config(base)
    m, n, cut = int(cfg.model.shaft_modes), int(cfg.model.blade_modes), cfg.model.blade_cutoff_hz
    step = simulate_step(base)
    if cut is None:
        blade = [(f"n = {2 * n}", [*base, f"model.blade_modes={2 * n}"])]
    else:  # the blade's Ritz basis: twice its cut-off, and its n functions unreduced
        blade = [(f"blade cut-off {2 * cut:g} Hz", [*base, f"model.blade_cutoff_hz={2 * cut:g}"]),
                 (f"n = {n} unreduced", [*base, "model.blade_cutoff_hz=null"])]
    below = "" if cut is None else f" below {cut:g} Hz"
    return [(f"m = {m}, n = {n}{below}, step {step:g} s (base)", base),
            (f"m = {2 * m}", [*base, f"model.shaft_modes={2 * m}"]),
            (f"m = {max(1, m // 2)}", [*base, f"model.shaft_modes={max(1, m // 2)}"]),
            *blade,
            (f"step {step / 2:g} s", [*base, f"integrator.step={step / 2:g}"])]


def simulate_step(overrides: list[str]) -> float:
    from pipeline.build import transient_setup_from

    return transient_setup_from(config(overrides)).step().step


def cell(row: dict, base: dict, key: str, scale: float, fmt: str) -> str:
    """A number of the row, and its change against the base row."""
    text = format(row[key] * scale, fmt)
    return text if row is base else f"{text} ({row[key] / base[key] - 1:+.2%})"


def table(rows: list[dict]) -> str:
    """The rows as markdown, with each number's change against the first row."""
    base = rows[0]
    out = ["| setting | movement [cm] | peak load [MN] | first contact [s] | its duration [s] | status | wall [s] |",
           "|---|---|---|---|---|---|---|"]
    for r in rows:
        cells = [cell(r, base, *c) for c in (("peak_disk_radial", 100, ".3f"), ("peak_contact_load", 1e-6, ".3f"),
                                              ("first_contact_time", 1, ".4f"), ("first_contact_duration", 1, ".4f"))]
        out.append(f"| {r['label']} | {' | '.join(cells)} | {r['status']} | {r['wall']:.0f} |")
    return "\n".join(out)


def jobs_option(argv: list[str]) -> tuple[int, list[str]]:
    """The ``--jobs N`` option (2 by default) and the other arguments (the overrides)."""
    if "--jobs" not in argv:
        return 2, argv
    i = argv.index("--jobs")
    return int(argv[i + 1]), argv[:i] + argv[i + 2:]


def measure_all(runs: list[tuple[str, list[str]]], base: list[str], jobs: int) -> list[dict]:
    """Every run's numbers (``measure``) in ``jobs`` processes, the kernels compiled once before."""
    simulate(config([*base, "transient.duration=0.001"]), progress=False)  # compile once (cached afterwards)
    return Parallel(n_jobs=jobs)(delayed(measure)(label, over) for label, over in runs)


def main(argv: list[str]) -> None:
    jobs, argv = jobs_option(argv)
    rows = measure_all(variants(argv), argv, jobs)
    print(f"5 cm blade-loss run-down, overrides {argv or '(default)'}:")
    print(table(rows))


if __name__ == "__main__":
    main(sys.argv[1:])
