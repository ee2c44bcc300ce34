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

from convergence_table import config, measure, table
from joblib import Parallel, delayed

from pipeline.stages.transient import simulate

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
    jobs = 2
    if "--jobs" in argv:
        i = argv.index("--jobs")
        jobs = int(argv[i + 1])
        argv = argv[:i] + argv[i + 2:]
    runs = [("default", argv)] + [(label, [*argv, *over]) for label, over in SWITCHES.items()]
    simulate(config([*argv, "transient.duration=0.001"]), progress=False)  # compile once (cached afterwards)
    rows = Parallel(n_jobs=jobs)(delayed(measure)(label, over) for label, over in runs)
    print(f"5 cm blade-loss run-down, one of the paper's choices at a time, overrides {argv or '(default)'}:")
    print(table(rows))


if __name__ == "__main__":
    main(sys.argv[1:])
