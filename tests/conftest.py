"""Shared fixtures: the composed default config and the physical rotor it describes."""

from __future__ import annotations

from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir

from pipeline.build import discretisation_from, rotor_from

ROOT = Path(__file__).resolve().parents[1]
CONF = ROOT / "conf"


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
