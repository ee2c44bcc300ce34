"""Shared fixtures: the composed default config and the physical rotor it describes."""

from __future__ import annotations

from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir

from pipeline.build import discretisation_from, rotor_from

ROOT = Path(__file__).resolve().parents[1]
CONF = ROOT / "conf"


@pytest.hookimpl(tryfirst=True)
def pytest_sessionstart(session):
    """Before the workers of a parallel run start (``-n 2``, the default): fill numba's disk cache with the
    transient's kernels in two processes at once (``pipeline.warm.fill_cache``), which would otherwise each
    compile the same kernels, side by side, on a fresh clone (a few seconds when the cache is full). Only for
    the whole suite (no paths given: ``testpaths``); a run of chosen files compiles what its tests call."""
    config = session.config
    if hasattr(config, "workerinput") or not (config.getoption("numprocesses", None) or 0):
        return
    if config.args_source != pytest.Config.ArgsSource.TESTPATHS:
        return
    import time

    from pipeline.warm import fill_cache

    report = config.pluginmanager.get_plugin("terminalreporter")
    t0 = time.perf_counter()
    failed = fill_cache()
    if report is not None:
        report.write_line(f"numba cache for the transient's kernels: {time.perf_counter() - t0:.0f} s"
                          + (f"; not filled: {'; '.join(failed)}" if failed else ""))


def compose_config(overrides: list[str] | None = None):
    """The project's config, composed as ``python -m pipeline`` would (without Hydra's run dir)."""
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        return compose(config_name="config", overrides=overrides or [])


@pytest.fixture(scope="session")
def cfg():
    return compose_config()


@pytest.fixture(scope="session")
def rotor(cfg):
    return rotor_from(cfg)


@pytest.fixture(scope="session")
def disc(cfg):
    return discretisation_from(cfg)


@pytest.fixture(scope="session")
def paper_rotor():
    """The rotor of the paper's model (+experiment=paper): the bearings fitted to the paper's system modes
    on its 1 - cos shaft basis with m = 6 (bearing=damped_paper)."""
    return rotor_from(compose_config(["+experiment=paper"]))


@pytest.fixture(scope="session")
def undamped_rotor():
    """The rotor on the paper's undamped rolling-element bearings (bearing=rolling_element), for the
    checks whose closed form or premise needs a conservative rotor."""
    return rotor_from(compose_config(["bearing=rolling_element"]))
