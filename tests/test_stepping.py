"""The transient's time step (solvers.transient.stepping): the stability function against closed forms,
the limit against the kernel itself (stable just below, blown up just above), the automatic step
against a run at half of it, and the refusal and the failure of a step beyond the limit."""

from __future__ import annotations

import json
import subprocess
import sys
import time

import numpy as np
import pandas as pd
import pytest

from pipeline.build import transient_setup_from
from pipeline.stages.transient import SimulationFailed, simulate
from solvers import rk, transient
from solvers.transient.stepping import nice_floor
from tests.conftest import ROOT, compose_config

#: the paper's shaft (1 - cos, m = 6, its bearings) with a root bearing 1000 times stiffer and 12 blade modes:
#: the top frequency 26 times that of the same shaft with 4 blade modes
STIFF = ["stage=transient", "integrator=rk4", "model.shaft_basis=paper", "model.shaft_modes=6", "bearing=damped_paper",
         "bearing.b1.kxx=1e12", "bearing.b1.kyy=1e12", "model.blade_modes=12", "clearance=2",
         "transient.bearing_failure=false"]
FAST = ["stage=transient", "integrator=rk4", "transient.duration=0.04", "transient.replay_frames=5",
        "model.blade_modes=2",
        "clearance=1"]


def test_the_stability_functions_are_the_closed_forms():
    """RK4's R(z) is the Taylor polynomial of e^z to fourth order, its imaginary-axis limit 2 sqrt 2 and
    its real-axis limit 2.7853; RK6 agrees with e^z to sixth order and exceeds 1 slightly on the
    imaginary axis (the weak instability the growth bound is for)."""
    z = np.array([0.3j, 1.7j, -2.1, -0.4 + 1.2j])
    np.testing.assert_allclose(rk.RK4.amplification(z), 1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24, rtol=1e-14)
    assert rk.RK4.stable_step(np.array([1j]), 1.0, 0.0) == pytest.approx(2 * np.sqrt(2), rel=1e-6)
    assert rk.RK4.stable_step(np.array([-1.0]), 1.0, 0.0) == pytest.approx(2.785293563, rel=1e-6)
    small = 0.05 * np.exp(1j * np.linspace(0, 2 * np.pi, 7))
    err = [np.abs(rk.RK6.amplification(z) - np.exp(z)).max() for z in (small, small / 2)]
    assert err[0] / err[1] == pytest.approx(2**7, rel=0.05), "sixth order: the error goes as z^7"
    assert abs(rk.RK6.amplification(np.array([0.5j]))[0]) - 1 == pytest.approx(2.39e-6, rel=0.01)
    # a longer run tolerates less of that growth per step: the limit falls with the duration
    lam = np.array([1000j])
    assert rk.RK6.stable_step(lam, 10.0, 1e-2) < rk.RK6.stable_step(lam, 0.1, 1e-2)


def test_the_limit_is_where_a_linear_oscillator_starts_to_grow():
    """A second method: integrate x'' + 2 zeta w x' + w^2 x = 0 with the tableau step by step; at 0.98 of
    the limit the amplitude decays, at 1.02 it grows."""
    w, zeta = 1000.0, 0.01
    lam = w * np.array([-zeta + 1j * np.sqrt(1 - zeta**2), -zeta - 1j * np.sqrt(1 - zeta**2)])
    for tableau in (rk.RK4, rk.RK6):
        limit = tableau.stable_step(lam, 1.0, 0.0)

        def f(t, y):
            return np.array([y[1], -2 * zeta * w * y[1] - w**2 * y[0]])

        amp = {}
        for factor in (0.98, 1.02):
            _, ys = rk.integrate(f, np.array([1.0, 0.0]), factor * limit, 4000, tableau)
            amp[factor] = np.abs(ys[-200:, 0]).max()
        assert amp[0.98] < 1.0 < amp[1.02], (tableau, amp)


def test_the_round_step_is_below_its_argument():
    for x, want in ((1.01e-4, 1e-4), (9.99e-5, 8e-5), (5.2e-6, 5e-6), (2.2e-5, 2e-5), (1.99e-5, 1.5e-5), (3e-7, 3e-7),
                    (1e-4, 1e-4), (1.19e-3, 1e-3)):
        assert nice_floor(x) == want


def test_the_default_step_is_chosen_from_the_limit_and_the_contact():
    """The default rotor: its top |lambda| (the shaft's fastest function, 4.2e4 1/s, above the reduced blade's
    5.9 kHz) gives RK4's limit 6.8e-5 s, half of which is longer than the contact's step: the disk on the case
    of every tip (the case's 1e10 N/m in series with the blade's E_b A_b / L = 5.85e8 N/m: 5.53e8 N/m per tip)
    rings at 4242 rad/s, a 50th of whose period, 2.96e-5 s, rounds to 2.5e-5 s. The paper's model (1 - cos
    shaft basis, m = 6, n = 4, top 1.0e4 1/s) takes the contact's 2e-5 s."""
    choice = transient_setup_from(compose_config(["stage=transient", "integrator=rk4"])).step()
    assert choice.automatic and choice.step == 2.5e-5
    assert choice.limit == pytest.approx(2.78 / choice.top_eigenvalue, rel=0.02)
    assert 6e-5 < choice.limit < 8e-5
    assert choice.contact_step == pytest.approx(2 * np.pi / 50 / choice.contact_frequency)
    assert choice.contact_step == pytest.approx(2.96e-5, rel=0.01)
    adaptive = transient_setup_from(compose_config(["stage=transient"])).step()  # rk43: a 20th while in contact
    assert adaptive.adaptive and adaptive.contact_step == pytest.approx(2 * np.pi / 20 / adaptive.contact_frequency)
    paper = transient_setup_from(compose_config(["stage=transient", "integrator=rk4", "+experiment=paper"])).step()
    assert paper.step == 2e-5 and 2e-4 < paper.limit < 3e-4


def test_exact_blades_step_at_the_free_limit_off_the_case_and_resolve_their_tips_on_it():
    """Exact blades (rk43): while a tip touches the case the ceiling resolves the tip ringing on it (a 10th
    of the pressed kernel's fastest period, 5.9 us); off the case that mode does not exist and the ceiling
    is 0.9 x the free kernel's stability limit (its blades' bending and stretch), 9x longer. Over the first
    contacts at 5 cm (0.04 s) the run takes fewer steps than one held to the contact's ceiling throughout,
    and finds the same disk movement (to 0.1 %) and transit-averaged contact load (to 2 %: 0.9 % measured).
    (The error control keeps a run right even with a ceiling beyond the limit, 3x tried: the ceiling's
    value is held by the first asserts, the run's by the last.)"""
    from solvers.transient import stepping

    over = ["stage=transient", "model.blade_model=exact", "clearance=5", "transient.duration=0.04"]
    choice = transient_setup_from(compose_config(over)).step()
    assert choice.contact_step == pytest.approx(2 * np.pi / (stepping.STEPS_PER_TIP_PERIOD * choice.top_eigenvalue))
    assert choice.step > 5 * choice.contact_step and choice.step < choice.limit * 3
    auto = simulate(compose_config(over), progress=False)
    held = simulate(compose_config([*over, f"integrator.step={choice.contact_step!r}"]), progress=False)
    assert held.result.step.step == pytest.approx(choice.contact_step)
    assert auto.result.steps < held.result.steps
    a, b = auto.summary(), held.summary()
    assert a.transit_contact_load.value > 1e6, "the run reaches the case"
    assert a.disk_radial.value == pytest.approx(b.disk_radial.value, rel=1e-3)
    assert a.transit_contact_load.value == pytest.approx(b.transit_contact_load.value, rel=2e-2)


def test_the_limit_holds_in_the_kernel():
    """The kernel with the stiff root bearing (held: a failing bearing would take the stiff mode away), at
    0.9 of the estimated limit, runs; at 1.1 it is refused, and with the check skipped it blows up within
    the run and ends failed as numerically unstable, not diverged. (An estimate 10 % off either way, e.g.
    the multi-blade model's frequencies, shifted by k Omega, fails this.)"""
    setup = transient_setup_from(compose_config(STIFF + ["transient.duration=0.01"]))
    limit = setup.step().limit
    assert 5e-6 < limit < 2e-5
    y0 = setup.initial_state()
    options = transient.RunOptions(duration=3e-3, decimate=1, bearing_failure=False)
    res = transient.run(setup.model, y0, options, rk.Integrator(method="rk4", step=0.9 * limit))
    assert res.status == "ok" and np.hypot(*res.disk_centre().T).max() < 0.05
    with pytest.raises(transient.StepTooLarge, match="integrator.step"):
        transient.run(setup.model, y0, options, rk.Integrator(method="rk4", step=1.1 * limit))
    with pytest.raises(transient.TransientFailed, match="numerically unstable") as err:
        transient.run(setup.model, y0, options, rk.Integrator(method="rk4", step=1.1 * limit), check_step=False)
    assert err.value.result.status == "failed" and err.value.result.time[-1] < 3e-3


def test_the_automatic_step_converges_on_a_stiff_rotor():
    """b1 = 1e12 N/m and n = 12: 'auto' takes a step 4 times the default's smaller, runs stably through
    the first contacts, and its peak contact load is that of half the step within 0.1 %."""
    runs = {step: simulate(compose_config(STIFF + ["transient.duration=0.02", f"integrator.step={step}"]),
                           progress=False) for step in ("auto", "2.5e-6")}
    auto = runs["auto"].result
    assert auto.status == "ok" and auto.step.automatic and auto.step.step == 5e-6
    half = runs["2.5e-6"]
    assert half.result.step.step == 0.5 * auto.step.step
    a, b = runs["auto"].summary(), half.summary()
    assert a.contact_load.value > 1e6, "the run reaches the case"
    assert a.contact_load.value == pytest.approx(b.contact_load.value, rel=1e-3)
    assert a.disk_radial.value == pytest.approx(b.disk_radial.value, rel=1e-3)


def _pipeline(args, timeout=600):
    return subprocess.run([sys.executable, "-m", "pipeline", *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=timeout)


def test_a_step_beyond_the_limit_is_refused_before_any_work(tmp_path):
    """The command line exits 2 naming the key, the value and the limit, and writes no job."""
    t0 = time.perf_counter()
    out = _pipeline(STIFF + ["integrator.step=2e-5", f"hydra.run.dir={tmp_path / 'run'}"])
    elapsed = time.perf_counter() - t0
    assert out.returncode == 2, out.stderr[-2000:]
    assert "integrator.step = 2e-05: beyond the stability limit 1.06e-05 s of rk4" in out.stderr
    assert not (tmp_path / "run" / "job.json").exists()
    print(f"refused in {elapsed:.1f} s")


def test_a_numerical_blow_up_fails_the_job_and_the_sweep_goes_on(tmp_path):
    """With the check skipped on purpose, the job with the step beyond the limit ends failed with the
    reason (its samples up to the blow-up written), the other job ends ok, the sweep exits 1."""
    sweep = tmp_path / "sweep"
    out = _pipeline(["-m", "integrator.step=4e-5,1e-3", "debug.skip_step_check=true", *FAST,
                     f"hydra.sweep.dir={sweep}"])
    assert out.returncode == 1, out.stderr[-3000:]
    s = pd.read_parquet(sweep / "sweep_summary.parquet")
    assert list(s.job_status) == ["ok", "failed"]
    assert "numerically unstable" in s.job_reason.iloc[1]
    jobs = [p for p in sorted(sweep.iterdir()) if p.is_dir() and not p.name.startswith(".")]
    status = json.loads((jobs[1] / "status.json").read_text())
    assert status["status"] == "failed" and "numerically unstable" in status["reason"]
    assert status["step"]["step"] == 1e-3 and status["step"]["stability_limit"] < 1e-3
    assert json.loads((jobs[0] / "status.json").read_text())["step"]["automatic"] is False


def test_a_blow_up_in_process_raises_with_the_part_computed():
    cfg = compose_config(FAST + ["integrator.step=1e-3", "debug.skip_step_check=true"])
    with pytest.raises(SimulationFailed, match="numerically unstable") as err:
        simulate(cfg, progress=False)
    assert err.value.simulation.result.status == "failed"
