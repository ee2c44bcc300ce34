"""Bad input stops before any work, with a message naming the key, the value and the rule."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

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
    ("rotor.root=wobbly", "rotor.root", "allowed"),
    ("stage=spectral", "stage", "allowed: modal"),
    ("bearing.b2.position=4.0", "bearing.b2.position", "0 <= z <= rotor.shaft.length"),
    ("bearing.b1.position=-0.1", "bearing.b1.position", ">= 0"),
    ("clearance=-2", "clearance", ">= 0"),
    ("rotor.shaft.density=nan", "rotor.shaft.density", "finite"),
    ("rotor.shaft.youngs_modulus=inf", "rotor.shaft.youngs_modulus", "finite"),
    ("rotor.shaft.youngs_modulus=1e-300", "rotor.shaft.youngs_modulus", ">= 1e+06"),  # accepted: 2e-6 Hz modes
    ("rotor.blades.youngs_modulus=117", "rotor.blades.youngs_modulus", ">= 1e+06"),  # GPa written as Pa
    ("rotor.shaft.density=7.833", "rotor.shaft.density", ">= 10"),
    ("rotor.blades.count=0", "rotor.blades.count", ">= 1"),
    ("rotor.blades.tip_radius=1.6", "rotor.blades.tip_radius", "R = r + L"),
    ("rub.friction_dynamic=0.2", "rub.friction_dynamic", "<= rub.friction_static"),
    ("rotor.shaft.length=abc", "rotor.shaft.length", "must be a number"),
    ("modal.unbalance_station=b7", "modal.unbalance_station", "allowed: b1, b2, b3"),
    ("modal.campbell_points=1", "modal.campbell_points", ">= 2"),
    ("fit_bearings=maybe", "fit_bearings", "true or false"),
    ("integrator.step=0", "integrator.step", "> 0"),
    ("transient.duration=-1", "transient.duration", "> 0"),
    ("integrator.method=euler", "integrator.method", "allowed: rk4, rk6"),
    ("speed.kind=magic", "speed.kind", "allowed"),
    ("speed.table_speed=[3000,2000,1000]", "speed.table_speed", "as many values as speed.table_time"),
    ("speed.table_time=[0,0]", "speed.table_time", "increase strictly"),
    ("stability.parameter=colour", "stability.parameter", "allowed"),
    ("stability.speed_points=1", "stability.speed_points", ">= 2"),
    ("stability.speed_rpm_max=-5", "stability.speed_rpm_max", "> 0"),
    ("model.blade_angles=wrong", "model.blade_angles", "allowed: frozen, coleman"),
    ("rub.friction_static=-0.1", "rub.friction_static", ">= 0"),
    ("bearing.b2.kxx=abc", "bearing.b2.kxx", "must be a number"),
    ("rotor.disk.mass=-5", "rotor.disk.mass", ">= 0"),
    ("rotor.blades.stagger_deg=120", "rotor.blades.stagger_deg", "<= 90"),
    ("stage=[modal,stiffness]", "stage", "stiffness runs alone"),
    ("stage=stiffness", "sweep_dir", "existing sweep directory"),
    ("debug.fault=meteor", "debug.fault", "allowed"),
    ("rotor.blades.count=2.5", "rotor.blades.count", "integer"),
    ("transient.decimate=0", "transient.decimate", ">= 1"),
    ("rub.case_exponent=0.5", "rub.case_exponent", ">= 1"),
    ("rub.case_stiffness=0", "rub.case_stiffness", "> 0"),
    ("+rub.penalty_stiffness=1e9", "rub.penalty_stiffness", "renamed rub.case_stiffness"),
    ("model.blade_model=elastic", "model.blade_model", "allowed: modal, exact"),
    ("transient.replay_magnification=0.5", "transient.replay_magnification", ">= 1"),
    ("model.exact_bending_modes=12", "model.exact_points", ">= model.exact_bending_modes + 3"),
    ("speed.spin_reaction=sometimes", "speed.spin_reaction", "true or false"),
    ("speed.min_speed=-5", "speed.min_speed", ">= 0 [rpm]"),
    ("rub.wear_bins=0", "rub.wear_bins", ">= 1"),
    ("stage=[transient,transient]", "stage", "at most once"),
    ("rotor.blades.count=2", "rotor.blades.count", ">= 3 blades"),
    ("rotor.blades.count=1", "rotor.blades.count", ">= 3 blades"),
    ("modal.unbalance_points=100000000", "modal.unbalance_points", "<= 100000"),
    ("rotor.speed_rpm=1e308", "rotor.speed_rpm", "<= 1e+06"),
    ("transient.loss_time=-1", "transient.loss_time", ">= 0"),
    ("transient.decimate=1000000", "transient.decimate", "must be <= the run's"),
    ("+integrator.stepp=1e-5", "integrator.stepp", "did you mean integrator.step?"),
    ("+transient.step=1e-5", "transient.step", "renamed integrator.step"),
    ("+rub.full_circumference=true", "rub.full_circumference", "removed"),
    ("+bearing.b2.kzz=1e6", "bearing.b2.kzz", "unknown key"),
    ("+colour=red", "colour", "unknown key"),
    ("transient.loss_time=2", "transient.loss_time", "must be < transient.duration = 1.2 [s]"),
    ("bearing.b2.cxx=-1e4", "bearing.b2.cxx", ">= 0 [N s/m]"),
    ("~bearing", "bearing", "not in struct"),
    ("rub.name=${oc.env:TIPRUB_SURELY_UNSET}", "rub.name", "TIPRUB_SURELY_UNSET"),
    ("+model.root_slope=free", "model.root_slope", "renamed rotor.root"),
    ("transient.divergence_limit=-1", "transient.divergence_limit", "must be auto or a number [m] > 0"),
    ("model.shaft_cutoff_hz=0", "model.shaft_cutoff_hz", "> 0 [Hz]"),
    ("model.blade_cutoff_hz=-5", "model.blade_cutoff_hz", "> 0 [Hz]"),
    ("bearing.b2.position=0.0", "bearing.b2.position", "bearing.b1 is at the same z"),
    ("rotor.disk.position=4.0", "rotor.disk.position", "must lie on the shaft, 0 <= z <= rotor.shaft.length = 3.5"),
]

#: a rotor file of your own gone wrong (issue 18), on the shipped overhung_fan: (overrides, key, rule)
BAD_ROTOR = [
    (["rotor.shaft.sections.core.start=0.3"], "rotor.shaft.sections.core.start",
     "must equal the end of rotor.shaft.sections.aft = 0.35 m"),
    (["rotor.shaft.sections.core.start=0.4"], "rotor.shaft.sections.core.start", "no gap and no overlap"),
    (["rotor.shaft.sections.aft.start=0.1"], "rotor.shaft.sections.aft.start", "the shaft's root, z = 0"),
    (["rotor.shaft.sections.fan.end=1.2"], "rotor.shaft.sections.fan.end", "must be > rotor.shaft.sections.fan.start"),
    (["rotor.shaft.sections.core.inner_radius=0.07"], "rotor.shaft.sections.core.inner_radius",
     "< rotor.shaft.sections.core.outer_radius"),
    (["+rotor.shaft.length=2.0"], "rotor.shaft.length", "either as rotor.shaft.sections or as one tube"),
    (["+rotor.shaft.sections.fan.colour=red"], "rotor.shaft.sections.fan.colour", "unknown key"),
    (["~rotor.shaft.sections.core.density"], "rotor.shaft.sections.core.density", "missing"),
    (["rotor.disks.turbine.position=2.5"], "rotor.disks.turbine.position",
     "must lie on the shaft, 0 <= z <= rotor.shaft.sections.fan.end = 1.9"),
    (["rotor.disks.compressor.mass=-1"], "rotor.disks.compressor.mass", ">= 0 [kg]"),
    (["bearing.b2.position=2.5"], "bearing.b2.position", "must lie on the shaft"),
    (["bearing.b2.position=0.4"], "bearing.b2.position", "bearing.b1 is at the same z"),
    (["bearing.b2.kxx=0", "bearing.b2.kyy=0"], "rotor.root", "the bearings do not hold the rotor"),
    (["rotor.root=pinned", "bearing.b1.position=0.0", "bearing.b2.kxx=0", "bearing.b2.kyy=0"], "rotor.root",
     "a pinned root needs"),
    (["rotor.root=hinged"], "rotor.root", "allowed: clamped, pinned, guided, free"),
    (["rotor.blades.tip_radius=0.9"], "rotor.blades.tip_radius", "must equal rotor.disk.outer_radius"),
    (["model.shaft_modes=12"], "model.shaft_modes", "too small for the spline basis"),
]


def test_stiffness_stage_needs_a_sweep_not_a_folder_of_runs(tmp_path):
    """outputs/runs holds single runs (each with .hydra/): aggregating it as a sweep is refused."""
    for name in ("2026-12-13_05-29-46", "2026-12-13_05-40-01"):
        (tmp_path / name / ".hydra").mkdir(parents=True)
    with pytest.raises(ConfigError, match="existing sweep directory"):
        validate(compose_config(["stage=stiffness", f"sweep_dir={tmp_path}"]))
    (tmp_path / "multirun.yaml").write_text("hydra: {}\n")
    validate(compose_config(["stage=stiffness", f"sweep_dir={tmp_path}"]))


@pytest.mark.parametrize("override,key,rule", BAD, ids=[b[0] for b in BAD])
def test_bad_value_names_key_and_rule(override, key, rule):
    cfg = compose_config([override])
    with pytest.raises(ConfigError) as err:
        validate(cfg)
    msg = str(err.value)
    assert msg.startswith(key), msg
    assert rule in msg, msg


@pytest.mark.parametrize("overrides,key,rule", BAD_ROTOR, ids=[" ".join(b[0]) for b in BAD_ROTOR])
def test_a_bad_rotor_file_names_key_and_rule(overrides, key, rule):
    """Sections with a gap or an overlap, a disk or a bearing off the shaft, two bearings at one z, a rotor its
    bearings do not hold, a bladed disk that does not fit its blades, a basis too small for the joins: each
    refused before any work, naming the key."""
    cfg = compose_config(["rotor=overhung_fan", "stage=modal", *overrides])
    with pytest.raises(ConfigError) as err:
        validate(cfg)
    msg = str(err.value)
    assert msg.startswith(key), msg
    assert rule in msg, msg


#: a rotor without a blade row (overhung_fan with ``rotor.blades=null``): what asks for blades is refused
BARE = ["rotor=overhung_fan", "rotor.blades=null"]
BAD_BARE = [
    (["stage=transient"], "rub.casing", "no tip can touch a case; use rub=none"),
    (["stage=transient", "rub=none"], "transient.blade_loss", "no blade can be lost"),
    (["stage=transient", "rub=none", "transient.blade_loss=false", "model.blade_model=exact"], "model.blade_model",
     "no blade row"),
    (["stage=stability", "stability.parameter=rub_stiffness"], "stability.parameter", "the 360 deg rub"),
    (["stage=stability", "stability.parametric.kind=case_load"], "stability.parametric.kind", "acts on a blade"),
    (["rotor.disk.outer_radius=-0.3"], "rotor.disk.outer_radius", "> 0"),
]


@pytest.mark.parametrize("overrides,key,rule", BAD_BARE, ids=[" ".join(b[0]) for b in BAD_BARE])
def test_a_rotor_without_blades_refuses_what_needs_them(overrides, key, rule):
    """No case to rub, no blade to lose, no exact blade, no 360 deg rub or case load in the stability stage:
    refused before any work, naming the key."""
    with pytest.raises(ConfigError) as err:
        validate(compose_config([*BARE, *overrides]))
    msg = str(err.value)
    assert msg.startswith(key), msg
    assert rule in msg, msg


def test_rigid_blades_run_in_the_transient_but_not_as_exact_blades():
    """``model.blades=rigid`` is a transient of its own (each blade a rigid body); the exact blade is a flexible one,
    so the two together are refused, naming the key."""
    validate(compose_config(["stage=transient", "model.blades=rigid"]))
    with pytest.raises(ConfigError) as err:
        validate(compose_config(["stage=transient", "model.blades=rigid", "model.blade_model=exact"]))
    assert str(err.value).startswith("model.blade_model"), str(err.value)
    assert "the exact blade is a flexible one" in str(err.value)


def test_a_rotor_without_blades_is_valid_for_every_stage():
    """The bare rotor with rub=none and no blade loss passes every stage's rules (the transient's step checked);
    a blade row that is neither a mapping nor null is refused."""
    validate(compose_config([*BARE, "stage=[modal,stability,transient]", "rub=none", "transient.blade_loss=false"]))
    with pytest.raises(ConfigError, match="rotor.blades = 5: must be the blade row's mapping"):
        validate(compose_config(["rotor=overhung_fan", "rotor.blades=5", "stage=modal"]))


def test_the_shipped_manifest_is_the_conf_directory():
    """``schema.SHIPPED`` (the files whose keys are the known ones) lists exactly the config files git tracks in
    each group: a new shipped file must be added to it."""
    from pipeline.schema import SHIPPED

    for group, names in SHIPPED.items():
        done = subprocess.run(["git", "ls-files", f"conf/{group}"], cwd=ROOT, capture_output=True, text=True)
        if done.returncode != 0:
            pytest.skip("not a git checkout")
        tracked = sorted(Path(line).stem for line in done.stdout.split() if line.endswith(".yaml"))
        assert tracked == sorted(names), group


@pytest.mark.parametrize("typo,key", [("blades:", "rotor.blade.count"), ("disks:", "rotor.disk_list.turbine."),
                                      ("diametral_inertia: 0.975", "rotor.disk.diametral_inertai"),
                                      ("model:", "modle.shaft_basis"), ("campbell_max_rpm:", "modal.campbel_max_rpm")])
def test_a_misspelled_key_in_a_rotor_file_of_your_own_is_refused(typo, key):
    """A rotor file of your own beside the shipped ones (overhung_fan's, one key misspelled): the key is refused
    by name, with the one meant (a misspelled blade row is no rotor without blades, a misspelled disk list no
    rotor without those disks)."""
    text = (ROOT / "conf" / "rotor" / "overhung_fan.yaml").read_text()
    wrong = {"blades:": "blade:", "disks:": "disk_list:", "diametral_inertia: 0.975": "diametral_inertai: 0.975",
             "model:": "modle:", "campbell_max_rpm:": "campbel_max_rpm:"}[typo]
    assert text.count(typo) == 1
    name = f"_typo_{abs(hash(typo)) % 10**8}"
    path = ROOT / "conf" / "rotor" / f"{name}.yaml"
    path.write_text(text.replace(typo, wrong))
    try:
        with pytest.raises(ConfigError) as err:
            validate(compose_config([f"rotor={name}", "stage=modal"]))
    finally:
        path.unlink()
    msg = str(err.value)
    assert msg.startswith(key) and "unknown key" in msg and "did you mean" in msg, msg


def test_a_rotor_without_its_blades_key_is_refused():
    """The blade row must be given, as a mapping or as null (a rotor without one): left out, it is named."""
    with pytest.raises(ConfigError, match="rotor.blades: missing from the config"):
        validate(compose_config(["rotor=overhung_fan", "~rotor.blades", "stage=modal"]))


def test_the_shipped_rotors_are_valid():
    """Both shipped rotors pass the rules, every stage on (the transient's step checked too)."""
    for name in ("sinha_fan", "overhung_fan"):
        validate(compose_config([f"rotor={name}", "stage=[modal,stability,transient]"]))


def test_a_model_that_asks_for_days_of_steps_is_refused():
    """The exact blade on a case of 1e15 N/m: the step chosen for it while a tip touches (the tip on the
    case rings at ~1e7 rad/s) would make a 1.2 s run on the case of more than 2e7 steps; refused up front
    (as the worst case: off the case its ceiling is the free kernel's, 52 us), naming the duration and
    the stiffness that asks for it. (The modal blade meets the same case through its own axial
    stiffness in series, and runs.)"""
    with pytest.raises(ConfigError, match="transient.duration = 1.2: more than 2e.07 steps.*rub.case_stiffness"):
        validate(compose_config(["model.blade_model=exact", "rub.case_stiffness=1e15"]))


def test_a_run_of_no_step_is_refused():
    """transient.duration below half a step would run no step and end 'ok' with the initial state."""
    with pytest.raises(ConfigError, match="transient.duration = 1e-05: shorter than half a step"):
        validate(compose_config(["transient.duration=1e-5", "integrator.step=3e-5"]))


def test_default_config_is_valid():
    validate(compose_config([]))


@pytest.mark.parametrize("override", ["rotor=nonexistent", "rotor.shaft.colour=red"])
def test_unknown_options_and_keys_are_rejected_by_hydra(override):
    with pytest.raises(ConfigCompositionException):
        compose_config([override])


MALFORMED = [("clearance=[1,2", "[1,2"), ("rotor=nonexistent", "rotor"), ("rotor.shaft.colour=red", "colour")]


#: a bad value of each kind through the command line (the in-process test above checks every rule; the
#: command line runs the same validation, so one of a kind shows the exit and the message get through)
CLI_BAD = ["rotor.shaft.length=-1.0", "rotor.shaft.density=nan", "rotor.shaft.length=abc",
           "model.shaft_basis=chebyshev", "rotor.blades.tip_radius=1.6", "bearing.b2.position=4.0",
           "rub.friction_dynamic=0.2", "integrator.step=0",
           "speed.table_speed=[3000,2000,1000]", "stage=[modal,stiffness]", "+integrator.stepp=1e-5",
           "rotor.blades.count=2", "modal.unbalance_station=b7",
           # the values that passed validation and then failed or misled (issue: hostile input), each as typed
           "rotor.blades.count=1", "rotor.speed_rpm=1e308", "modal.unbalance_points=100000000", "~bearing",
           "rub.name=${oc.env:TIPRUB_SURELY_UNSET}", "bearing.b2.cxx=-1e4", "transient.loss_time=2",
           "rotor.shaft.youngs_modulus=1e-300", "stage=[transient,transient]"]


@pytest.mark.parametrize("override,key", [(b[0], b[1]) for b in BAD if b[0] in CLI_BAD] + MALFORMED,
                         ids=[b[0] for b in BAD if b[0] in CLI_BAD] + [m[0] for m in MALFORMED])
def test_cli_exits_nonzero_fast_and_writes_nothing(tmp_path, override, key):
    """Bad input through the real command line: non-zero exit before any work (no stage starts), the key in
    the message, and no run folder left (Hydra makes it before the job starts; it held only Hydra's files and
    the log). Not timed: it takes about 2 s alone, more on a loaded machine."""
    run_dir = tmp_path / "run"
    out = subprocess.run([sys.executable, "-m", "pipeline", override, f"hydra.run.dir={run_dir}"], cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert out.returncode != 0
    assert key in out.stderr
    assert not re.search(r"stage \w+: start", out.stderr + out.stdout), "a refused config starts no stage"
    assert not run_dir.exists(), "a refused run leaves no folder (it held only Hydra's files and the log)"


def _group_options():
    """Each option of each group (a bearing set named after a rotor with that rotor: its stations are that
    rotor's) and each experiment."""
    conf = ROOT / "conf"
    rotors = {p.stem for p in (conf / "rotor").glob("*.yaml")}
    for group in ("rotor", "bearing", "rub", "speed", "integrator"):
        for path in sorted((conf / group).glob("*.yaml")):
            own = group == "bearing" and path.stem in rotors
            yield f"{group}={path.stem}" + (f" rotor={path.stem}" if own else "")
    for path in sorted((conf / "experiment").glob("*.yaml")):
        yield f"+experiment={path.stem}"


@pytest.mark.parametrize("override", list(_group_options()))
def test_every_shipped_config_composes_and_validates(override):
    """Every option of every config group and every named experiment composes with the main config
    and passes validation (a shipped config with a bad value would stop a user's first run)."""
    validate(compose_config(override.split()))


# -- keys of earlier versions: refused with a message naming the new key ------------------------------

from pipeline.schema import RENAMED, check_overrides, known_keys  # noqa: E402


@pytest.mark.parametrize("old", sorted(RENAMED))
def test_an_old_key_names_its_new_home(old):
    """Each key that moved (issue 12: the rub case, the speed law and the integrator became config groups)
    is refused on the command line and when a config adds it, naming where it went; its new key exists."""
    new = RENAMED[old]
    for check in (lambda: check_overrides([f"{old}=1"]), lambda: validate(compose_config([f"+{old}=1"]))):
        with pytest.raises(ConfigError) as err:
            check()
        msg = str(err.value)
        assert msg.startswith(old), msg
        assert new.key in msg, msg
    keys, _ = known_keys()
    groups = {p.name for p in (ROOT / "conf").iterdir() if p.is_dir()}
    assert new.key in keys or new.key in groups, new.key


def test_an_old_key_on_the_command_line_exits_2_with_the_new_key(tmp_path):
    out = subprocess.run([sys.executable, "-m", "pipeline", "stage=transient", "transient.step=1e-5",
                          f"hydra.run.dir={tmp_path / 'run'}"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert out.returncode == 2
    assert "transient.step: renamed integrator.step" in out.stderr
    assert not (tmp_path / "run").exists()


def test_the_new_keys_work(tmp_path):
    """The renamed keys and the new groups compose and reach the inputs."""
    from pipeline.build import integrator_from, rub_case_from, speed_profile_from

    cfg = compose_config(["integrator=rk6", "integrator.step=2e-6", "speed=table", "speed.table_speed=[3000,1500]",
                          "rub=filler_10", "rub.case_exponent=1.5", "clearance=7"])
    validate(cfg)
    assert integrator_from(cfg).method == "rk6" and integrator_from(cfg).step == 2e-6
    speed = speed_profile_from(cfg)
    assert speed.kind == "table" and speed.table_speed[1] == pytest.approx(1500 * 2 * 3.141592653589793 / 60)
    case = rub_case_from(cfg)
    assert case.name == "filler_10" and case.filler_stiffness == 1e7 and case.case_exponent == 1.5
    assert case.clearance == pytest.approx(0.07)


def test_the_base_options_are_the_inputs_defaults():
    """conf/rub/air_gap.yaml, conf/speed/torque_balance.yaml, conf/integrator/rk4.yaml and the transient
    section give the solver inputs' own defaults: a default has one value, wherever it is read."""
    from pipeline.build import blade_loss_from, integrator_from, rub_case_from, run_options_from, speed_profile_from
    from solvers import transient
    from solvers.rk import Integrator

    cfg = compose_config([])
    assert rub_case_from(cfg) == transient.RubCase(clearance=0.05)
    assert speed_profile_from(cfg) == transient.SpeedProfile()
    assert integrator_from(cfg) == Integrator()
    assert run_options_from(cfg) == transient.RunOptions()
    assert blade_loss_from(cfg) == transient.BladeLoss()
