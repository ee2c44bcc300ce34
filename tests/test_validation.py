"""Bad input stops before any work, with a message naming the key, the value and the rule."""

from __future__ import annotations

import subprocess
import sys

import pytest
from hydra.errors import ConfigCompositionException

from pipeline.schema import ConfigError, validate
from tests.conftest import ROOT, compose_config

BAD = [
    ("rotor.shaft.length=-1.0", "rotor.shaft.length", "> 0"),
    ("rotor.shaft.length=0", "rotor.shaft.length", "> 0"),
    ("rotor.shaft.inner_radius=0.08", "rotor.shaft.inner_radius", "< rotor.shaft.outer_radius"),
    ("rotor.shaft.inner_radius=0.07", "rotor.shaft.inner_radius", "< rotor.shaft.outer_radius"),
    ("model.shaft_modes=0", "model.shaft_modes", ">= 1"),
    ("model.shaft_modes=2.5", "model.shaft_modes", "integer"),
    ("model.blade_modes=0", "model.blade_modes", ">= 1"),
    ("model.shaft_basis=chebyshev", "model.shaft_basis", "allowed: paper, legendre"),
    ("model.root_slope=wobbly", "model.root_slope", "allowed"),
    ("stage=spectral", "stage", "allowed: modal"),
    ("bearing.b2.position=4.0", "bearing.b2.position", "0 <= z <= rotor.shaft.length"),
    ("bearing.b1.position=-0.1", "bearing.b1.position", ">= 0"),
    ("clearance=-2", "clearance", ">= 0"),
    ("rotor.shaft.density=nan", "rotor.shaft.density", "finite"),
    ("rotor.shaft.youngs_modulus=inf", "rotor.shaft.youngs_modulus", "finite"),
    ("rotor.blades.count=0", "rotor.blades.count", ">= 1"),
    ("rotor.blades.tip_radius=1.6", "rotor.blades.tip_radius", "R = r + L"),
    ("rub.friction_dynamic=0.2", "rub.friction_dynamic", "<= rub.friction_static"),
    ("rotor.shaft.length=abc", "rotor.shaft.length", "must be a number"),
    ("modal.unbalance_station=b7", "modal.unbalance_station", "allowed: b1, b2, b3"),
    ("modal.campbell_points=1", "modal.campbell_points", ">= 2"),
    ("fit_bearings=maybe", "fit_bearings", "true or false"),
]


@pytest.mark.parametrize("override,key,rule", BAD, ids=[b[0] for b in BAD])
def test_bad_value_names_key_and_rule(override, key, rule):
    cfg = compose_config([override])
    with pytest.raises(ConfigError) as err:
        validate(cfg)
    msg = str(err.value)
    assert msg.startswith(key), msg
    assert rule in msg, msg


def test_default_config_is_valid():
    validate(compose_config([]))


@pytest.mark.parametrize("override", ["rotor=nonexistent", "rotor.shaft.colour=red"])
def test_unknown_options_and_keys_are_rejected_by_hydra(override):
    with pytest.raises(ConfigCompositionException):
        compose_config([override])


@pytest.mark.parametrize("override,key", [("rotor.shaft.length=-1.0", "rotor.shaft.length"),
                                          ("bearing.b3.position=9", "bearing.b3.position")])
def test_cli_exits_nonzero_and_writes_nothing(tmp_path, override, key):
    run_dir = tmp_path / "run"
    out = subprocess.run([sys.executable, "-m", "pipeline", override, f"hydra.run.dir={run_dir}"], cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode != 0
    assert key in out.stderr
    written = [p for p in run_dir.rglob("*") if p.is_file() and ".hydra" not in p.parts and p.suffix != ".log"]
    assert written == [], written
