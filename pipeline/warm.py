"""What a sweep's process loads before its jobs are forked from it (``hydra/launcher=fork``'s ``warm``): the
compiled transient kernels, read from numba's cache on their first call in a process (about half a second),
and the first job's transient set-up, which a job of the same config then takes as it is; and what fills
numba's disk cache before parallel processes would each compile the same kernels (``fill_cache``: the test
suite's workers, ``tests/conftest.py``)."""

from __future__ import annotations

import dataclasses
import logging
import subprocess
import sys

from omegaconf import DictConfig

from .schema import CONF_DIR

log = logging.getLogger(__name__)


def kernels(cfg: DictConfig) -> None:
    """Build the transient of ``cfg`` (the sweep's first job's) and run its first two steps (not recorded), so
    that the kernels it calls are loaded in this process; nothing for a sweep without the transient stage."""
    stages = [cfg.stage] if isinstance(cfg.stage, str) else list(cfg.stage)
    if "transient" not in stages:
        return
    from solvers import transient

    from .build import transient_setup_from

    setup = transient_setup_from(cfg)
    step = setup.step(not cfg.debug.skip_step_check)
    brief = dataclasses.replace(setup.options, duration=2 * step.step, decimate=1, chunks=1)
    transient.run(setup.model, setup.initial_state(), brief, setup.integrator, check_step=False, choice=step)


#: the parts of ``compile_part``: each compiles what the other does not need (the right-hand side, which
#: both need, in both), so that two processes fill numba's cache in about the time of the larger part
PARTS = ("adaptive", "fixed")


def compile_part(part: str) -> None:
    """Compile the transient's kernels of one of PARTS into numba's disk cache (or load them from it), on
    0.2 ms runs of the default model: 'fixed', the step's choice (``stepping.central_differences``) and the
    fixed-step loops (RK4's and the central difference's); 'adaptive', the error-controlled loop, its
    ceiling chosen from a stand-in step basis instead of the model's (the loop's code does not depend on
    the step)."""
    import numpy as np
    from hydra import compose, initialize_config_dir

    from solvers import transient
    from solvers.transient.stepping import StepBasis, choose_step

    from .build import transient_setup_from

    methods = ["rk4", "cd"] if part == "fixed" else ["rk43"]
    for method in methods:
        with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
            over = ["stage=transient", "transient.duration=2e-4", "transient.decimate=1", f"integrator={method}"]
            setup = transient_setup_from(compose(config_name="config", overrides=over))
        if part == "fixed":
            choice = setup.step()
        else:
            stand_in = StepBasis(eigenvalues=np.array([-1.0e6]), contact_frequency=1.0e4)
            choice = choose_step(stand_in, setup.integrator, setup.options.duration)
        transient.run(setup.model, setup.initial_state(), setup.options, setup.integrator, choice=choice)


def fill_cache(timeout: float = 900.0) -> list[str]:
    """Run ``compile_part`` for every part at once, each in its own process (``python -m pipeline.warm
    PART``), and wait for them; the parts that failed, each with the end of its error output (a failure
    here is reported, not raised: whatever calls the kernels next compiles them itself)."""
    procs = {part: subprocess.Popen([sys.executable, "-m", "pipeline.warm", part], stdout=subprocess.DEVNULL,
                                    stderr=subprocess.PIPE, text=True, cwd=CONF_DIR.parent) for part in PARTS}
    failed = []
    for part, proc in procs.items():
        try:
            _, err = proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.communicate()
            err = f"no result in {timeout:g} s"
        if proc.returncode != 0:
            last = err.strip().splitlines()[-1] if err.strip() else f"exit status {proc.returncode}"
            failed.append(f"{part}: {last}")
    return failed


if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] not in PARTS:
        sys.exit(f"usage: python -m pipeline.warm {{{','.join(PARTS)}}}")
    compile_part(sys.argv[1])
