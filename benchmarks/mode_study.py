"""Convergence of the blade-loss transient with the mode counts and the shaft basis (not a test).

Runs the free run-down (case out of reach) and the 5 cm hard rub on the default config for several
shaft bases, shaft mode counts m and blade mode counts n, and prints the peak disk movement, the
peak total contact load and the first contact's duration. The paper's basis (1 - cos) converges
slowly with the overhung disk; the Legendre basis converges, but moves the rest frequencies, so its
rows use the bearings refitted for it (conf/experiment/converged.yaml).
Run: python benchmarks/mode_study.py"""

from __future__ import annotations

from pathlib import Path

from hydra import compose, initialize_config_dir

from pipeline.stages.transient import simulate, summary_row

CONF = Path(__file__).resolve().parents[1] / "conf"
REFIT = ["bearing.b2.kxx=5.1630763e7", "bearing.b2.kyy=5.1630763e7", "bearing.b3.kxx=1.0431460e7",
         "bearing.b3.kyy=1.0431460e7"]


def peaks(overrides: list[str]) -> dict:
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        cfg = compose(config_name="config", overrides=["stage=transient", *overrides])
    return summary_row(simulate(cfg, progress=False).summary())


def row(label: str, overrides: list[str]) -> None:
    free = peaks(["clearance=100", *overrides])
    rub = peaks(["clearance=5", *overrides])
    print(f"  {label:34s} free {free['peak_disk_radial'] * 100:6.2f} cm at {free['speed_at_peak_rpm']:5.0f} rpm | "
          f"5 cm: {rub['peak_disk_radial'] * 100:6.2f} cm, {rub['peak_contact_load'] / 1e6:5.2f} MN, "
          f"first contact {rub['first_contact_duration']:.3f} s ({rub['status']})")


if __name__ == "__main__":
    print("paper's shaft basis, default bearings:")
    for m in (4, 6, 8, 12):
        row(f"m = {m}, n = 4", [f"model.shaft_modes={m}"])
    for n in (2, 3, 6, 8, 12):
        row(f"m = 6, n = {n}", [f"model.blade_modes={n}"])
    print("Legendre shaft basis, bearings refitted for it:")
    for m in (6, 8, 12):
        row(f"m = {m}, n = 4", ["model.shaft_basis=legendre", f"model.shaft_modes={m}", *REFIT])
    for n in (6, 8, 12):
        row(f"m = 12, n = {n}", ["model.shaft_basis=legendre", "model.shaft_modes=12", f"model.blade_modes={n}",
                                 *REFIT])
