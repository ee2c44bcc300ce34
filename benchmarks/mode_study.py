"""Convergence of the blade-loss transient with the mode counts and the shaft basis (not a test).

Runs the free run-down (case out of reach) and the 5 cm hard rub on the paper's model and on the
default for several shaft and blade mode counts m and n, and prints the peak disk movement, the peak
total contact load and the first contact's duration. The paper's basis (1 - cos) converges slowly
with the overhung disk; the default's Legendre basis converges (benchmarks/convergence_table.py gives
the default's table with each setting doubled).
Run: python benchmarks/mode_study.py"""

from __future__ import annotations

from pathlib import Path

from hydra import compose, initialize_config_dir

from pipeline.stages.transient import simulate, summary_row

CONF = Path(__file__).resolve().parents[1] / "conf"
#: the paper's model (its shaft basis, n = 4, frozen angles, no spin softening or reaction, the paper's gap)
#: on the bearings fitted for it
PAPER = ["+experiment=paper"]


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
    print("the paper's model (+experiment=paper):")
    for m in (4, 6, 8, 12):
        row(f"m = {m}, n = 4", [*PAPER, f"model.shaft_modes={m}"])
    for n in (2, 3, 6, 8, 12):
        row(f"m = 6, n = {n}", [*PAPER, f"model.blade_modes={n}"])
    print("the default model (Legendre shaft basis, bearings fitted for it; n = 20 blade functions reduced to "
          "their modes below 3 kHz and 2 static shapes):")
    for m in (6, 8, 12, 24):
        row(f"m = {m}, default blade", [f"model.shaft_modes={m}"])
    for n in (4, 6, 8, 12, 16, 20):
        row(f"m = 12, n = {n} unreduced", [f"model.blade_modes={n}", "model.blade_cutoff_hz=null"])
