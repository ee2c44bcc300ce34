"""The central-difference rule (``integrator=cd``, ``rk.CentralDifference``, ``loop.integrate_central``):
its stability against the closed form h omega < 2 and in the kernel, its second order on the rotor
against a fine RK4 run, the exact blade's first impact against the error-controlled rk43 run, in
fewer evaluations, and its long step off the case: the samples inside it, and steps that the samples do
not set."""

from __future__ import annotations

import numpy as np
import pytest

from pipeline.build import transient_setup_from
from pipeline.stages.transient import simulate
from solvers import rk, transient
from tests.conftest import compose_config
from tests.test_stepping import STIFF


def test_an_undamped_mode_keeps_its_amplitude_up_to_h_omega_2():
    """|R| = 1 for an undamped mode (lambda = +-i omega) while h omega < 2 and above 1 beyond, so the
    stability limit is 2 / omega (Hughes, 9.1); a damped mode decays; a first-order mode v' = lambda v,
    its acceleration carried from rates predicted a step ahead, is stable while h |lambda| <= 1: the
    recursion of (h v, h^2 a) has the characteristic polynomial r^2 - (1 + 3z/2) r + z/2, whose root -1
    comes at z = -1; checked by stepping v' = -1000 v with the rule itself at 0.95 and 1.05 ms."""
    z = 1j * np.array([0.5, 1.0, 1.9, 1.999])
    np.testing.assert_allclose(rk.CD.amplification(z), 1.0, atol=1e-12)
    assert np.all(rk.CD.amplification(1j * np.array([2.01, 2.5])) > 1.0)
    assert rk.CD.stable_step(np.array([3.0e4j, -3.0e4j]), 1.0, 1e-2) == pytest.approx(2.0 / 3.0e4, rel=1e-6)
    assert np.all(rk.CD.amplification(np.array([-0.02 + 1.0j, -0.1 + 1.5j])) < 1.0)
    assert rk.CD.amplification(np.array([-1.0]))[0] == pytest.approx(1.0)
    assert rk.CD.amplification(np.array([-1.05]))[0] > 1.0

    def decay(t, y):  # v' = -1000 v
        return np.array([y[1], -1000.0 * y[1]])

    for factor, grows in ((0.95, False), (1.05, True)):
        _, ys = rk.integrate(decay, np.array([0.0, 1.0]), factor * 1e-3, 2000, rk.CD)
        with np.errstate(over="ignore", invalid="ignore"):
            assert (not np.isfinite(ys[-1, 1]) or abs(ys[-1, 1]) > 1.0) == grows


def test_a_damped_mode_decays_below_the_limit_and_grows_above_it():
    """A second method for the damped mode's spectral radius: x'' + 2 zeta w x' + w^2 x = 0 stepped by the
    rule itself (``rk.integrate``) at 0.98 of ``stable_step`` decays, at 1.02 grows; the limit is below the
    undamped 2 / w (damping shortens it)."""
    w, zeta = 1000.0, 0.05
    lam = w * np.array([-zeta + 1j * np.sqrt(1 - zeta**2), -zeta - 1j * np.sqrt(1 - zeta**2)])
    limit = rk.CD.stable_step(lam, 1.0, 0.0)
    assert 1.8 / w < limit < 2.0 / w

    def f(t, y):
        return np.array([y[1], -2 * zeta * w * y[1] - w**2 * y[0]])

    with np.errstate(over="ignore", invalid="ignore"):
        amp = {factor: np.abs(rk.integrate(f, np.array([1.0, 0.0]), factor * limit, 4000, rk.CD)[1][-200:, 0]).max()
               for factor in (0.98, 1.02)}
    assert amp[0.98] < 1.0 and not amp[1.02] <= 1.0, amp  # grown, or past the floats (nan)


def test_the_limit_holds_in_the_kernel():
    """The rotor on the stiff root bearing at 0.9 of the central difference's estimated limit runs; at 1.1
    it is refused, and with the check skipped it blows up within the run and fails as numerically
    unstable (the limit is RK4's 2.83 / omega x 2 / 2.83 on the same fastest mode)."""
    setup = transient_setup_from(compose_config(STIFF + ["transient.duration=0.01"]))
    rk4_limit = setup.step().limit
    y0 = setup.initial_state()
    options = transient.RunOptions(duration=3e-3, decimate=1, bearing_failure=False)
    limit = transient.step_of(setup.model, rk.Integrator(method="cd"), 3e-3, float(y0[-1])).limit
    assert limit == pytest.approx(rk4_limit * 2.0 / 2.8284, rel=0.05)
    res = transient.run(setup.model, y0, options, rk.Integrator(method="cd", step=0.9 * limit))
    assert res.status == "ok" and np.hypot(*res.disk_centre().T).max() < 0.05
    with pytest.raises(transient.StepTooLarge, match="integrator.step"):
        transient.run(setup.model, y0, options, rk.Integrator(method="cd", step=1.1 * limit))
    with pytest.raises(transient.TransientFailed, match="numerically unstable"):
        transient.run(setup.model, y0, options, rk.Integrator(method="cd", step=1.1 * limit), check_step=False)


def _end_state(over: list[str]) -> np.ndarray:
    """The disk centre (u, v) [m] and the rotor angle [rad] at the end of 0.01 s of the default run-down."""
    res = simulate(compose_config(["stage=transient", "transient.duration=0.01", "transient.decimate=1",
                                   *over]), progress=False).result
    assert res.status == "ok" and res.time[-1] == pytest.approx(0.01)
    return np.r_[res.disk_centre()[-1], res.state[-1, -2]]


def test_the_rule_is_of_second_order_on_the_rotor():
    """Before the first contact (0.01 s of the default run-down): the errors of the disk centre and of the
    rotor angle at the end against RK4 at 2 us (converged to 1e-13 m against 1 us) fall by 4 (3.5-4.5)
    each time the step is halved, 40 -> 20 -> 10 -> 5 us."""
    reference = _end_state(["integrator=rk4", "integrator.step=2e-6"])
    errors = np.array([np.abs(_end_state(["integrator=cd", f"integrator.step={h}"]) - reference)
                       for h in (4e-5, 2e-5, 1e-5, 5e-6)])
    disk, angle = errors[:, :2].max(axis=1), errors[:, 2]
    for error in (disk, angle):
        ratios = error[:-1] / error[1:]
        assert np.all((ratios > 3.5) & (ratios < 4.5)), ratios


def test_the_exact_blades_first_impact_in_fewer_evaluations():
    """The exact blade at 5 cm to 0.045 s (past the first impact's transit-averaged peak at 0.037 s): the
    automatic central-difference step gives the movement within 0.05 % and the transit-averaged load within
    3 % (about the load's numerical scatter, docs/paper-notes.md) of the rk43 run's, in under a third of its
    evaluations."""
    over = ["stage=transient", "model.blade_model=exact", "transient.duration=0.045"]
    ours, theirs = (simulate(compose_config([*over, *m]), progress=False) for m in (["integrator=cd"], []))
    assert ours.result.step.step == pytest.approx(8e-6)
    a, b = ours.summary(), theirs.summary()
    assert b.transit_contact_load.value > 5e6, "the run reaches the case"
    assert a.disk_radial.value == pytest.approx(b.disk_radial.value, rel=5e-4)
    assert a.transit_contact_load.value == pytest.approx(b.transit_contact_load.value, rel=3e-2)
    assert ours.result.evaluations < theirs.result.evaluations / 3


def _exact_run(over: list[str]):
    res = simulate(compose_config(["stage=transient", "model.blade_model=exact", "integrator=cd", *over]),
                   progress=False).result
    assert res.status == "ok"
    return res


def test_the_long_steps_samples_inside_them_are_the_steps_interpolant():
    """The exact blade's first 0.01 s at 5 cm, before any tip nears the case: every step is long (for this
    run 2 steps of 8 us), every sample stored (decimate 1), those inside a long step by its cubic Hermite
    interpolant. Against RK4 at 1 us the disk centre's error at a sample inside a step is that at the
    step's ends, interpolated (the error is the rule's, smooth in time): within 2 % of the disk's
    movement over the step (measured 0.01 %); a sample frozen at the step's start would be 50 % off."""
    res = _exact_run(["transient.duration=0.01", "transient.decimate=1"])
    stride = res.step.stride
    assert stride > 1 and res.evaluations == res.steps // stride + 1
    ref = simulate(compose_config(["stage=transient", "model.blade_model=exact", "integrator=rk4",
                                   "integrator.step=1e-6", "transient.duration=0.01",
                                   f"transient.decimate={round(res.step.step / 1e-6)}"]), progress=False).result
    at = np.searchsorted(res.time, ref.time - 1e-12)
    assert np.allclose(res.time[at], ref.time, rtol=0, atol=1e-12) and np.array_equal(at, np.arange(len(at)))
    error, centre = res.disk_centre() - ref.disk_centre(), res.disk_centre()
    ends = np.arange(0, len(at) - stride, stride)
    worst, moved = 0.0, 0.0
    for k in range(1, stride):
        share = k / stride
        between = (1 - share) * error[ends] + share * error[ends + stride]
        worst = max(worst, np.abs(error[ends + k] - between).max())
        moved = max(moved, np.abs(centre[ends + stride] - centre[ends]).max())
    assert worst < 0.02 * moved, (worst, moved)


def test_the_steps_do_not_depend_on_the_samples():
    """The exact blade to 0.02 s (its first contacts from 0.013 s, long steps before and short ones on the
    case): storing every step or every 7th changes neither the evaluations nor any extreme, and the
    samples they share are the same."""
    runs = [_exact_run(["transient.duration=0.02", f"transient.decimate={k}"]) for k in (1, 7)]
    every, some = runs
    assert every.evaluations == some.evaluations and every.steps == some.steps
    assert every.peaks.transit_load[0] > 0.0, "a tip reaches the case"
    for name in ("disk_radius", "contact_load", "transit_load", "first_contact", "tip_load"):
        np.testing.assert_array_equal(getattr(every.peaks, name), getattr(some.peaks, name))
    shared = np.searchsorted(every.time, some.time - 1e-12)
    np.testing.assert_allclose(every.state[shared], some.state, rtol=1e-12, atol=1e-15)
