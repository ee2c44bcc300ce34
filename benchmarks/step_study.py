"""Step-size and penalty-stiffness study of the blade-loss transient (not a test).

Runs the 2 cm clearance case (the disk is held) for 0.3 s with halved time steps and with stiffer
penalties, and prints the peak total contact load, the peak disk movement and their changes.
Run: python benchmarks/step_study.py"""

from __future__ import annotations

from pathlib import Path

from hydra import compose, initialize_config_dir

from pipeline.stages.transient import simulate, summary_row

CONF = Path(__file__).resolve().parents[1] / "conf"


def peaks(overrides: list[str]) -> tuple[float, float, str]:
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        cfg = compose(config_name="config", overrides=["stage=transient", "clearance=2", "transient.duration=0.3",
                                                        *overrides])
    sim = simulate(cfg, progress=False)
    res = sim.result
    s = summary_row(sim.summary())
    return s["peak_contact_load"], s["peak_disk_radial"], res.status


def study(name: str, key: str, values: list[str], fixed: list[str]) -> None:
    print(f"{name}:")
    prev = None
    for v in values:
        load, move, status = peaks([f"{key}={v}", *fixed])
        change = "" if prev is None else f"  change {load / prev[0] - 1:+.2%} load, {move / prev[1] - 1:+.3%} movement"
        print(f"  {key}={v:8s} peak contact {load / 1e6:8.3f} MN, peak movement {move * 100:7.3f} cm "
              f"({status}){change}")
        prev = (load, move)


if __name__ == "__main__":
    study("time step (penalty 1e9 N/m)", "integrator.step", ["4e-5", "2e-5", "1e-5", "5e-6"], [])
    study("penalty stiffness (step 1e-5 s)", "rub.case_stiffness", ["3e8", "1e9", "3e9", "1e10"],
          ["integrator.step=1e-5"])
