"""The error-controlled integrator (issue 14): the embedded pairs' order conditions, their order under
the error control on a smooth linear case, rejection and acceptance at a contact onset (a point mass on a
penalty wall against its closed form), and on the rotor: the 5 cm case's peak contact load against a
fixed-step run at a quarter of the fixed step, samples that do not steer the steps, and the energy
balance."""

from __future__ import annotations

import numpy as np
import pytest

from solvers import rk
from solvers.contact import penalty_force
from tests.conftest import compose_config

PAIRS = [rk.RK43, rk.DP54]


def _order_conditions(b, a, c):
    """The residuals of the conditions of orders 1-4 for weights b of the tableau (a, c)."""
    ac = a @ c
    return np.array([b.sum() - 1, b @ c - 1 / 2, b @ c**2 - 1 / 3, b @ ac - 1 / 6, b @ c**3 - 1 / 4,
                     b @ (c * ac) - 1 / 8, b @ (a @ c**2) - 1 / 12, b @ (a @ ac) - 1 / 24])


@pytest.mark.parametrize("pair", PAIRS, ids=lambda p: p.name)
def test_embedded_pairs_meet_their_order_conditions(pair):
    """b meets the conditions of its order (up to 4 here), b_hat = b - error those of the embedded order
    and not the next one; the rows of A sum to c; the last stage is the step's result (first same as
    last)."""
    b_hat = pair.b - pair.error
    np.testing.assert_allclose(_order_conditions(pair.b, pair.a, pair.c)[:8], 0.0, atol=1e-14)
    k = {3: 4, 4: 8}[pair.embedded_order]
    np.testing.assert_allclose(_order_conditions(b_hat, pair.a, pair.c)[:k], 0.0, atol=1e-14)
    if k < 8:
        assert np.abs(_order_conditions(b_hat, pair.a, pair.c)[k:]).max() > 1e-3
    np.testing.assert_allclose(pair.a.sum(axis=1), pair.c, atol=1e-15)
    np.testing.assert_allclose(pair.a[-1], pair.b, atol=1e-15)


def _oscillator(t, y):
    """y'' + 0.1 y' + y = 0 as a first-order system."""
    return np.array([y[1], -y[0] - 0.1 * y[1]])


def _oscillator_exact(t):
    w = np.sqrt(1 - 0.05**2)
    return np.exp(-0.05 * t) * (np.cos(w * t) + 0.05 / w * np.sin(w * t))


@pytest.mark.parametrize("pair", PAIRS, ids=lambda p: p.name)
def test_error_control_gives_the_pairs_order(pair):
    """On a damped oscillator (closed form), a tolerance 16 x smaller takes 16^(1/(p_hat + 1)) x the
    steps (the step follows the embedded order p_hat's local error) and, the propagated solution being of
    order p_hat + 1, a global error about 16 x smaller."""
    runs = {tol: rk.integrate_adaptive(_oscillator, [1.0, 0.0], 20.0, pair, tol, tol, 5.0) for tol in (1e-6, 1e-6 / 16)}
    steps = {tol: len(r.times) - 1 for tol, r in runs.items()}
    error = {tol: abs(r.states[-1, 0] - _oscillator_exact(20.0)) for tol, r in runs.items()}
    assert steps[1e-6 / 16] / steps[1e-6] == pytest.approx(16 ** (1 / (pair.embedded_order + 1)), rel=0.1)
    assert 8.0 < error[1e-6] / error[1e-6 / 16] < 32.0
    assert error[1e-6] < 1e-4
    assert runs[1e-6].times[-1] == 20.0


def _bounce(pair, tolerance):
    """A unit mass at 1 m/s from 0.1037 m before a linear penalty wall of 1e6 N/m (contact period 2 pi ms):
    the run, the rebound velocity and the contact time (crossings of the wall, interpolated)."""
    k, d = 1e6, 0.1037

    def f(t, y):
        return np.array([y[1], -penalty_force(y[0], y[1], k, 0.0)])

    res = rk.integrate_adaptive(f, [-d, 1.0], 0.25, pair, tolerance, tolerance, 0.05)
    x, t = res.states[:, 0], res.times
    cross = np.flatnonzero(np.diff(np.sign(x)) != 0)
    times = [t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i]) for i in cross]
    return res, res.states[-1, 1], times[1] - times[0], times


@pytest.mark.parametrize("pair", PAIRS, ids=lambda p: p.name)
def test_a_point_mass_bounces_off_a_penalty_wall_as_the_closed_form_says(pair):
    """Free flight at the ceiling, steps rejected at the onset, short steps through the contact: the
    rebound velocity is -1 m/s and the contact lasts pi sqrt(m / k) (closed form), within 1e-4; the
    free flights before and after take the ceiling."""
    res, rebound, contact, times = _bounce(pair, 1e-8)
    assert rebound == pytest.approx(-1.0, rel=1e-4)
    assert contact == pytest.approx(np.pi * np.sqrt(1.0 / 1e6), rel=1e-4)
    assert res.rejected > 0
    steps = np.diff(res.times)
    inside = (res.times[1:] > times[0]) & (res.times[:-1] < times[1])
    assert steps[inside].max() < 0.1 * np.pi * 1e-3
    assert steps[:3].max() == 0.05  # before the wall: the ceiling


def test_a_looser_tolerance_bounces_less_accurately_with_fewer_steps():
    """The error control is what resolves the contact: 1e-4 takes fewer steps and misses the closed form
    by more than 1e-8 does, but by less than 1 %."""
    loose, tight = _bounce(rk.RK43, 1e-4), _bounce(rk.RK43, 1e-8)
    assert len(loose[0].times) < len(tight[0].times)
    assert abs(loose[2] / (np.pi * 1e-3) - 1) > abs(tight[2] / (np.pi * 1e-3) - 1)
    assert abs(loose[1] + 1.0) < 1e-2


def _simulate(overrides):
    from pipeline.stages.transient import simulate

    return simulate(compose_config(["stage=transient", *overrides]), progress=False).result


def test_peak_contact_load_at_5_cm_matches_a_quarter_of_the_fixed_step():
    """The default (rk43) 5 cm run's peak contact load and disk radius over the first 0.05 s (the first
    impacts) within 0.5 % of fixed-step RK4 at a quarter of its automatic step (3.75 us), the first
    contact within a ceiling, the stored disk centre (dense output) within 0.2 % of the fine run's at the
    same times; a quarter of the fine run's evaluations."""
    ours = _simulate(["transient.duration=0.05"])
    every = round(float(ours.time[1]) / 3.75e-6)  # the fine run stores at our sample times (600 us)
    fine = _simulate(["transient.duration=0.05", "integrator=rk4", "integrator.step=3.75e-6",
                      f"transient.decimate={every}"])
    assert ours.step.adaptive and not fine.step.adaptive
    np.testing.assert_allclose(ours.time[:-1], fine.time[:-1], atol=1e-12)  # dense output at the fine run's steps
    centre, reference = ours.disk_centre()[:-1], fine.disk_centre()[:-1]  # ... on the fine run's own samples
    assert np.abs(centre - reference).max() < 2e-3 * np.abs(reference).max()
    assert ours.peaks.contact_load[0] == pytest.approx(fine.peaks.contact_load[0], rel=5e-3)
    assert ours.peaks.disk_radius[0] == pytest.approx(fine.peaks.disk_radius[0], rel=5e-3)
    assert abs(ours.peaks.first_contact[0] - fine.peaks.first_contact[0]) < ours.step.step
    assert ours.evaluations < fine.evaluations / 4


def test_samples_do_not_steer_the_steps():
    """The stored samples are the steps' dense output: decimate 1 and 10 take the same steps, give the
    same extremes, and the coarser samples equal the finer ones at their times; the last sample is the
    run's end."""
    a, b = (_simulate(["transient.duration=0.0301", f"transient.decimate={d}"]) for d in (1, 10))
    assert a.steps == b.steps and a.rejected == b.rejected
    assert a.peaks.contact_load[0] == b.peaks.contact_load[0]
    assert a.peaks.disk_radius[0] == b.peaks.disk_radius[0]
    idx = np.searchsorted(a.time, b.time - 1e-12)
    np.testing.assert_allclose(a.time[idx], b.time, atol=1e-15)
    np.testing.assert_allclose(a.state[idx], b.state, rtol=0, atol=1e-12 * np.abs(b.state).max())
    assert a.time[-1] == b.time[-1] == 0.0301
    assert np.all(np.diff(a.time) > 0)
