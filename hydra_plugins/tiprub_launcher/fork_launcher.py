"""tiprub's local parallel launcher, ``hydra/launcher=fork``: each job of a sweep runs in a process forked
from the sweep's own, at most ``n_jobs`` at a time.

A forked job starts in a few milliseconds with everything the sweep's process has imported (``preload``:
tiprub's stages, numpy, scipy, numba, pandas, Rerun), where a fresh worker process (joblib's loky) spends
seconds importing them again; its result (Hydra's ``JobReturn``) comes back through a pipe. A job that
dies (SIGKILL, the out-of-memory killer) is reported failed and takes no other job with it; a job that
exits (``sys.exit``: a config refused) stops the sweep from starting more, and the sweep exits with its
code once the running jobs are done; a SIGTERM or SIGINT to the sweep is passed to the running jobs (each
writes its status), no job starts after it, and the sweep then fails. Where ``os.fork`` does not exist
(Windows) the jobs run one after the other in the sweep's process, as under ``hydra/launcher=basic``."""

import copy
import importlib
import logging
import multiprocessing
import os
import pickle
import signal
import sys
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field
from multiprocessing.connection import wait
from pathlib import Path
from typing import Any

from hydra.core.config_store import ConfigStore
from hydra.core.hydra_config import HydraConfig
from hydra.core.utils import JobReturn, JobStatus, configure_log, filter_overrides, run_job, setup_globals
from hydra.plugins.launcher import Launcher
from hydra.types import HydraContext, TaskFunction
from omegaconf import DictConfig, open_dict, read_write

log = logging.getLogger(__name__)

#: what a sweep of tiprub's imports before its first fork (every job then has it without importing it)
TIPRUB_PRELOAD = ["pipeline.stages.modal", "pipeline.stages.transient", "pipeline.stages.stability",
                  "pipeline.aggregate"]

#: ... and loads into it (the compiled kernels of the transient: ``pipeline.warm``)
TIPRUB_WARM = ["pipeline.warm:kernels"]


@dataclass
class ForkLauncherConf:
    _target_: str = "hydra_plugins.tiprub_launcher.fork_launcher.ForkLauncher"
    #: jobs running at once; -1: as many as this process may use cores
    n_jobs: int = -1
    #: modules imported once in the sweep's process before the first fork
    preload: list[str] = field(default_factory=lambda: list(TIPRUB_PRELOAD))
    #: functions ("module:name") called with the first job's config after the imports, before the first fork
    #: (a failure is logged and the sweep goes on: the jobs then do the work themselves)
    warm: list[str] = field(default_factory=lambda: list(TIPRUB_WARM))


# (no ``from __future__ import annotations`` here: Hydra's plugin scan runs this module outside sys.modules,
# where a dataclass cannot resolve string annotations)
ConfigStore.instance().store(group="hydra/launcher", name="fork", node=ForkLauncherConf, provider="tiprub")


class JobDied(RuntimeError):
    """A forked job ended without a result (killed by a signal, or its process failed outside the job)."""


class SweepStopped(RuntimeError):
    """The sweep received SIGTERM or SIGINT: the jobs not started by then never ran."""


def usable_cores() -> int:
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def job_count(n_jobs: int, jobs: int) -> int:
    """How many jobs run at once: ``n_jobs`` (-1: the usable cores), at most ``jobs``, at least 1."""
    if n_jobs == 0 or n_jobs < -1:
        raise ValueError(f"hydra.launcher.n_jobs = {n_jobs}: must be >= 1, or -1 (every usable core)")
    return max(1, min(jobs, usable_cores() if n_jobs == -1 else n_jobs))


def failed_return(overrides: Sequence[str], error: BaseException) -> JobReturn:
    ret = JobReturn(overrides=list(overrides), status=JobStatus.FAILED)
    ret.return_value = error
    return ret


def portable(ret: JobReturn) -> JobReturn:
    """``ret`` with a return value that pickles (a job's exception may not: it is then described)."""
    try:
        pickle.dumps(ret._return_value)
    except Exception:  # noqa: BLE001 (any failure to pickle)
        ret._return_value = RuntimeError(repr(ret._return_value))
    return ret


class ForkLauncher(Launcher):
    def __init__(self, n_jobs: int = -1, preload: Sequence[str] = (), warm: Sequence[str] = ()) -> None:
        super().__init__()
        job_count(n_jobs, 1)  # refused before any job: the key, the value, the rule
        self.n_jobs = n_jobs
        self.preload, self.warm = list(preload), list(warm)
        self.config: DictConfig | None = None
        self.task_function: TaskFunction | None = None
        self.hydra_context: HydraContext | None = None

    def setup(self, *, hydra_context: HydraContext, task_function: TaskFunction, config: DictConfig) -> None:
        self.config = config
        self.hydra_context = hydra_context
        self.task_function = task_function

    def job_config(self, idx: int, overrides: Sequence[str]) -> DictConfig:
        """The config of job ``idx`` (composed in the job's own process: side by side)."""
        assert self.hydra_context is not None and self.config is not None
        cfg = self.hydra_context.config_loader.load_sweep_config(self.config, list(overrides))
        with open_dict(cfg):
            cfg.hydra.job.id = f"{cfg.hydra.job.name}_{idx}"
            cfg.hydra.job.num = idx
        return cfg

    def run_one(self, idx: int, overrides: Sequence[str]) -> JobReturn:
        assert self.hydra_context is not None and self.task_function is not None
        cfg = self.job_config(idx, overrides)
        HydraConfig.instance().set_config(cfg)
        return run_job(hydra_context=self.hydra_context, task_function=self.task_function, config=cfg,
                       job_dir_key="hydra.sweep.dir", job_subdir_key="hydra.sweep.subdir")

    def warm_up(self, idx: int, overrides: Sequence[str]) -> None:
        """Call the ``warm`` functions with the task config of job ``idx`` (what every job would otherwise load
        itself; a job of the same config then finds it all done)."""
        if not self.warm:
            return
        try:
            cfg = self.job_config(idx, overrides)
            HydraConfig.instance().set_config(cfg)
            task = copy.deepcopy(cfg)
            with read_write(task), open_dict(task):
                del task["hydra"]
        except Exception as err:  # noqa: BLE001 (an optimisation: the jobs then load it themselves)
            log.warning("hydra/launcher=fork: warm-up skipped (%s: %s)", type(err).__name__, err)
            return
        for target in self.warm:
            module, _, name = target.partition(":")
            try:
                getattr(importlib.import_module(module), name)(task)
            except Exception as err:  # noqa: BLE001 (as above)
                log.warning("hydra/launcher=fork: warm-up %s skipped (%s: %s)", target, type(err).__name__, err)

    def launch(self, job_overrides: Sequence[Sequence[str]], initial_job_idx: int) -> Sequence[JobReturn]:
        setup_globals()
        assert self.config is not None
        configure_log(self.config.hydra.hydra_logging, self.config.hydra.verbose)
        Path(str(self.config.hydra.sweep.dir)).mkdir(parents=True, exist_ok=True)
        jobs = [(initial_job_idx + i, list(o)) for i, o in enumerate(job_overrides)]
        if not hasattr(os, "fork"):
            log.warning("hydra/launcher=fork: no os.fork here; the %d jobs run one after the other", len(jobs))
            return [self.run_one(idx, o) for idx, o in jobs]
        width = job_count(self.n_jobs, len(jobs))
        for name in self.preload:
            importlib.import_module(name)
        self.warm_up(*jobs[0])
        log.info(f"Launching {len(jobs)} jobs, {width} at a time, each in a forked process")
        for idx, overrides in jobs:
            log.info(f"\t#{idx} : {' '.join(filter_overrides(overrides))}")
        returns = Pool(self, width).run(jobs)
        configure_log(self.config.hydra.hydra_logging, self.config.hydra.verbose)
        return returns


def job_main(launcher: ForkLauncher, idx: int, overrides: Sequence[str], conn) -> None:
    """A forked job: run it and send ("return", JobReturn) or ("exit", code) through ``conn``."""
    for sig in (signal.SIGTERM, signal.SIGINT):
        signal.signal(sig, signal.SIG_DFL)  # the job installs its own (pipeline.signals)
    os.setpgid(0, 0)  # a Ctrl-C reaches the sweep alone, which passes it on once
    try:
        message: tuple[str, Any] = ("return", portable(launcher.run_one(idx, overrides)))
    except SystemExit as stop:
        message = ("exit", stop.code)
    except BaseException as err:  # noqa: BLE001 (reported to the sweep, which goes on)
        message = ("return", portable(failed_return(overrides, err)))
    sys.stdout.flush()
    sys.stderr.flush()
    conn.send(message)
    conn.close()


class Pool:
    """At most ``width`` forked jobs at a time, started in order as earlier ones end."""

    def __init__(self, launcher: ForkLauncher, width: int) -> None:
        self.launcher, self.width = launcher, width
        self.context = multiprocessing.get_context("fork")
        self.running: dict[Any, tuple[int, list[str], Any]] = {}  # sentinel -> (idx, overrides, process)
        self.pipes: dict[int, Any] = {}
        self.messages: dict[int, tuple[str, Any]] = {}
        self.stop_signal: int | None = None
        self.exit_code: Any = None

    def start(self, idx: int, overrides: list[str]) -> None:
        receive, send = self.context.Pipe(duplex=False)
        proc = self.context.Process(target=job_main, args=(self.launcher, idx, overrides, send),
                                    name=f"job {idx}", daemon=False)
        proc.start()
        send.close()
        self.running[proc.sentinel] = (idx, overrides, proc)
        self.pipes[idx] = receive

    def forward(self, signum: int, frame: Any) -> None:
        """SIGTERM or SIGINT to the sweep: to every running job; start no more."""
        self.stop_signal = signum
        for _, _, proc in self.running.values():
            if proc.pid is not None:
                try:
                    os.kill(proc.pid, signum)
                except ProcessLookupError:
                    pass

    def receive(self, idx: int) -> None:
        conn = self.pipes.pop(idx)
        try:
            if conn.poll():
                self.messages[idx] = conn.recv()
        except (EOFError, OSError, pickle.UnpicklingError):
            pass
        conn.close()

    def finish(self, sentinel: Any) -> JobReturn | None:
        """The ended job's return (None: it exited; ``exit_code`` then holds its code)."""
        idx, overrides, proc = self.running.pop(sentinel)
        proc.join()
        if idx in self.pipes:
            self.receive(idx)
        kind, value = self.messages.pop(idx, ("died", None))
        if kind == "exit":
            self.exit_code = value
            return None
        if kind == "return":
            return value
        code = proc.exitcode
        how = f"killed by {signal.Signals(-code).name}" if code is not None and code < 0 else f"exit status {code}"
        log.error("job %d (%s) ended without a result: %s", idx, " ".join(overrides), how)
        return failed_return(overrides, JobDied(f"job {idx} ({' '.join(overrides)}) {how}"))

    def run(self, jobs: list[tuple[int, list[str]]]) -> list[JobReturn]:
        pending = deque(jobs)
        returns: dict[int, JobReturn | None] = {}
        previous = {sig: signal.signal(sig, self.forward) for sig in (signal.SIGTERM, signal.SIGINT)}
        try:
            while pending or self.running:
                while pending and len(self.running) < self.width and self.stop_signal is None \
                        and self.exit_code is None:
                    self.start(*pending.popleft())
                if not self.running:
                    break
                ready = wait(list(self.running) + list(self.pipes.values()))
                for idx, conn in list(self.pipes.items()):  # a result larger than the pipe holds is read
                    if conn in ready:                       # before its process can end
                        self.receive(idx)
                for sentinel in [s for s in ready if s in self.running]:
                    idx = self.running[sentinel][0]
                    returns[idx] = self.finish(sentinel)
        finally:
            for sig, handler in previous.items():
                signal.signal(sig, handler)
        if self.exit_code is not None:
            sys.exit(self.exit_code)
        if self.stop_signal is not None:
            name = signal.Signals(self.stop_signal).name
            for idx, overrides in pending:
                returns[idx] = failed_return(overrides, SweepStopped(f"job {idx} never started: the sweep "
                                                                     f"received {name}"))
        return [returns[idx] for idx, _ in jobs]
