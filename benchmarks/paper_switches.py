"""What each of the paper's choices changes (docs/paper-notes.md, "The paper's choices"; not a test).

The 5 cm blade-loss run-down on the default model, then with one of the paper's choices at a time
(conf/experiment/paper.yaml: its shaft basis with m = 6 on the bearings fitted for it, n = 4 blade
functions, frozen blade angles, no spin softening, Eq. 25 without the spin reaction, the paper's gap),
and with all of them (+experiment=paper). Per row: the peak disk-centre movement, the peak total contact
load, the first contact and its duration, each against the first row.

Run: OPENBLAS_NUM_THREADS=1 python benchmarks/paper_switches.py [overrides ...] [--jobs N]
(e.g. transient.duration=0.15 for the first impact only)"""

from __future__ import annotations

import sys

from convergence_table import jobs_option, measure_all, table

SWITCHES = {
    "the paper's shaft basis, m = 6 (bearings fitted for it)": ["model.shaft_basis=paper", "model.shaft_modes=6",
                                                                "bearing=damped_paper"],
    "n = 4 blade functions": ["model.blade_modes=4"],
    "frozen blade angles (modal stage only)": ["model.blade_angles=frozen"],
    "no spin softening": ["model.spin_softening=false"],
    "no spin reaction (Eq. 25)": ["speed.spin_reaction=false"],
    "the paper's gap": ["rub.tip_position=paper"],
    "all of them (+experiment=paper)": ["+experiment=paper"],
}


def main(argv: list[str]) -> None:
    jobs, argv = jobs_option(argv)
    runs = [("default", argv)] + [(label, [*argv, *over]) for label, over in SWITCHES.items()]
    rows = measure_all(runs, argv, jobs)
    print(f"5 cm blade-loss run-down, one of the paper's choices at a time, overrides {argv or '(default)'}:")
    print(table(rows))


if __name__ == "__main__":
    main(sys.argv[1:])
