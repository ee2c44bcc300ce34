"""The blade-loss transient: compiled equations against the matrix model, integrator order,
contact law, steady state, run-down against a scipy reference, sweep-rate shift of the peak."""

from __future__ import annotations

import functools
import importlib
from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from solvers import rk, transient
from solvers.bases import BladeBasis, ShaftBasis
from solvers.contact import filler_force, friction_coefficient, penalty_force, plough_torque
from solvers.system import assemble_bladed_rotor
from solvers.transient.reference import matrix_rhs

W0 = 100 * np.pi


def _small(rotor, count=4, m=2, n=1):
    r = replace(rotor, blades=replace(rotor.blades, count=count))
    return r, assemble_bladed_rotor(r, ShaftBasis("paper", r.shaft.length, m), BladeBasis("geometric", 1.0, n))


def _model(br, rotor, speed=None, clearance=10.0, unbalances=None, **case):
    speed = speed or transient.SpeedProfile("constant")
    return transient.build(br, rotor, transient.RubCase(clearance=clearance, **case), speed,
                           unbalances or transient.Unbalances())


def _run(tm, y0, duration, step, method="rk4", **options):
    return transient.run(tm, y0, transient.RunOptions(duration=duration, **options),
                         transient.Integrator(method=method, step=step))


def _matrix_rhs(br, t, y, wdot, loss_moment=0.0, loss_angle=0.0, offset=0.0):
    """The same equations from the assembled fixed-frame matrices (BladedRotor.parts), no contact."""
    return matrix_rhs(br, y, wdot, [(loss_moment, loss_angle, offset)] if loss_moment else [])


@pytest.mark.parametrize("blades", ["flexible", "rigid", "none"])
def test_compiled_equations_match_the_matrix_model(rotor, blades):
    """The compiled closed-form equations against the fixed-frame matrices of the blades' Lagrangian, at a random
    state during a run-down with an unbalance: flexible blades (three functions each), rigid ones (no functions:
    each blade a rigid body of its own) and a rotor without a blade row."""
    r = replace(rotor, blades=None) if blades == "none" else rotor
    basis = None if blades == "none" else BladeBasis("geometric", 1.0, 3 if blades == "flexible" else 0)
    br = assemble_bladed_rotor(r, ShaftBasis("paper", rotor.shaft.length, 4), basis)
    rotor = r
    decel = 25.0
    unb = transient.Unbalances(loss_moment=10.0, loss_angle=1.1, axial_offset=0.125)
    tm = _model(br, rotor, transient.SpeedProfile("constant_deceleration", deceleration=decel), unbalances=unb)
    rng = np.random.default_rng(3)
    n = tm.size
    y = np.concatenate([rng.normal(size=n) * 1e-3, rng.normal(size=n) * 1e-1, [0.7, 280.0]])
    ours, _ = transient.rhs(tm, 0.5, y)
    ref = _matrix_rhs(br, 0.5, y, -decel, 10.0, 1.1, 0.125)
    np.testing.assert_allclose(ours, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())


@pytest.mark.parametrize("absent", [(1,), (0, 3), (0, 1, 2, 4), (0, 1, 2, 3, 4)])
@pytest.mark.parametrize("first", ["all present", "these present"])
def test_compiled_equations_with_missing_blades_match_the_matrix_model(rotor, absent, first):
    """With blades missing, where the shaft's effective mass turns with the rotor (its inverse updated at
    low rank from the first one the kernel made, with every blade present or with these blades), the
    compiled equations against the fixed-frame matrices of the present blades, at two rotor angles, the
    blades (three functions each) in a run-down with an unbalance."""
    from solvers.transient.build import fresh, new_state
    from solvers.transient.rhs import rhs

    r, br = _small(rotor, count=6, m=4, n=3)
    present = np.array([j not in absent for j in range(6)])
    tm = _model(br, r, transient.SpeedProfile("constant_deceleration", deceleration=25.0),
                unbalances=transient.Unbalances(residual_moment=0.2, residual_angle=0.4, axial_offset=0.125))
    kernel = fresh(tm)
    rng = np.random.default_rng(11)
    n = tm.size
    if first == "all present":
        y = np.concatenate([rng.normal(size=n) * 1e-3, rng.normal(size=n) * 1e-1, [0.2, 280.0]])
        rhs(0.5, y, np.zeros(y.size), kernel, new_state(kernel))
    state = new_state(kernel, present)
    for theta in (0.7, 2.9):
        y = np.concatenate([rng.normal(size=n) * 1e-3, rng.normal(size=n) * 1e-1, [theta, 280.0]])
        ours = np.zeros(y.size)
        rhs(0.5, y, ours, kernel, state)
        ref = matrix_rhs(replace(br, present=tuple(bool(p) for p in present)), y, -25.0, [(0.2, 0.4, 0.125)])
        np.testing.assert_allclose(ours, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())


def test_spin_reaction_solves_the_spin_and_lateral_equations_together(rotor):
    """With ``spin_reaction`` the compiled right-hand side satisfies J W' = -gas W^2 - m_r e_t.(c'' +
    offset phi'') together with the matrix model's lateral equations at that W' (solved here from the
    assembled matrices, where the lateral accelerations are affine in W')."""
    br = assemble_bladed_rotor(rotor, ShaftBasis("paper", rotor.shaft.length, 4), BladeBasis("geometric", 1.0, 3))
    gas, mr, phi, off = 1.5e-3, 10.0, 1.1, 0.125
    rotor = replace(rotor, speed=W0)
    polar = transient.rotor_polar_inertia(br, rotor)
    speed = transient.SpeedProfile("torque_balance", gas_torque=gas * W0**2, spin_reaction=True)
    tm = _model(br, rotor, speed, unbalances=transient.Unbalances(loss_moment=mr, loss_angle=phi, axial_offset=off))
    rng = np.random.default_rng(5)
    n, ns = tm.size, tm.ns
    y = np.concatenate([rng.normal(size=n) * 1e-3, rng.normal(size=n) * 1e-1, [0.7, 280.0]])
    ours, _ = transient.rhs(tm, 0.5, y)
    et = np.array([-np.sin(0.7 + phi), np.cos(0.7 + phi)])

    def reaction(wdot):
        a = _matrix_rhs(br, 0.5, y, wdot, mr, phi, off)[n:n + ns]
        return mr * et @ (br.ops.centre @ a + off * br.ops.slope @ a)

    r0, r1 = reaction(0.0), reaction(1.0)
    wdot = (-gas * 280.0**2 - r0) / (polar + r1 - r0)
    ref = _matrix_rhs(br, 0.5, y, wdot, mr, phi, off)
    assert ours[-1] == pytest.approx(wdot, rel=1e-9)
    np.testing.assert_allclose(ours, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())


@pytest.mark.parametrize("absent", [(), (1,), (0, 2)])
def test_spin_rate_response_is_the_lateral_equations_derivative(rotor, absent):
    """The closed-form d(dy/dt)/d(Omega') of the modal blades (``lateral.spin_rate_response``, which the
    spin reaction uses) equals the difference of the lateral equations solved at Omega' + 1 and at
    Omega' (they are affine in it), with a blade or two missing (where the blades' own j1 terms no longer
    cancel round the disk) and with tip contacts."""
    from solvers.transient.build import fresh, new_state
    from solvers.transient.contacts import blade_frames, tip_contacts
    from solvers.transient.lateral import lateral, spin_rate_response

    r, br = _small(rotor, count=5, m=3, n=2)
    unb = transient.Unbalances(loss_moment=10.0, loss_angle=1.1, axial_offset=0.125)
    tm = _model(br, r, clearance=0.0, unbalances=unb, case_stiffness=1e7)
    kernel = fresh(tm)
    present = np.ones(5, dtype=bool)
    present[list(absent)] = False
    state = new_state(kernel, present)
    rng = np.random.default_rng(7)
    n = tm.size
    y = np.concatenate([rng.normal(size=n) * 1e-3, rng.normal(size=n) * 1e-1, [0.7, 280.0]])
    blade_frames(y[2 * n], kernel.blades, kernel.scratch)
    tip_contacts(y, kernel, state)
    assert state.tips.force.max() > 0.0
    base, plus, ours = np.zeros(y.size), np.zeros(y.size), np.zeros(y.size)
    lateral(0.5, y, plus, 3.0, kernel, state)
    lateral(0.5, y, base, 2.0, kernel, state)
    spin_rate_response(0.5, y, ours, kernel, state)
    ref = plus - base
    np.testing.assert_allclose(ours, ref, rtol=1e-7, atol=1e-9 * np.abs(ref).max())


def test_steady_unbalance_state_stays_steady(rotor):
    """The initial state (Eq. 47 in multi-blade coordinates) is an exact periodic solution."""
    _, br = _small(rotor, count=6, m=3, n=2)
    y0 = transient.steady_unbalance_state(br, W0, 0.1, 0.3, 0.125)
    tm = _model(br, rotor, unbalances=transient.Unbalances(residual_moment=0.1, residual_angle=0.3, axial_offset=0.125))
    res = _run(tm, y0, 0.04, 2e-5, decimate=5)
    r = np.hypot(*res.disk_centre().T)
    assert r.max() / r.min() - 1 < 1e-6


@pytest.mark.parametrize("tab,ratio", [(rk.RK4, 16.0), (rk.RK6, 64.0)])
def test_runge_kutta_order(tab, ratio):
    """Halving the step divides the error by 2^order on a smooth problem (damped oscillator)."""
    def f(t, y):
        return np.array([y[1], -4.0 * y[0] - 0.2 * y[1] + np.cos(3.0 * t)])

    ref = solve_ivp(f, (0, 2.0), [1.0, 0.0], method="DOP853", rtol=1e-13, atol=1e-14).y[:, -1]
    errs = []
    for steps in (40, 80):
        _, y = rk.integrate(f, np.array([1.0, 0.0]), 2.0 / steps, steps, tab)
        errs.append(np.abs(y[-1] - ref).max())
    assert errs[0] / errs[1] == pytest.approx(ratio, rel=0.25)


def _bounce(force, m, v0, h, steps):
    """A point mass at v0 [m/s] hitting a wall at x = 0 with the normal force law ``force(x, v)``:
    (contact duration [s], rebound velocity [m/s], largest penetration [m])."""
    def f(t, y):
        return np.array([y[1], -force(y[0], y[1]) / m])

    t, y = rk.integrate(f, np.array([-1e-3, v0]), h, steps, rk.RK4)
    inside = y[:, 0] > 0
    start, end = np.argmax(inside), len(inside) - np.argmax(inside[::-1])
    return t[end] - t[start], y[-1, 1], y[:, 0].max()


def test_point_mass_hits_a_penalty_wall():
    """Contact time pi sqrt(m/k) and elastic rebound with the same speed (energy conserved)."""
    m, k, v0 = 2.0, 1e7, 3.0
    h = np.pi * np.sqrt(m / k) / 400
    duration, rebound, _ = _bounce(lambda x, v: penalty_force(x, v, k, 0.0), m, v0, h, 2000)
    assert duration == pytest.approx(np.pi * np.sqrt(m / k), rel=5e-3)
    assert rebound == pytest.approx(-v0, rel=1e-6)


def test_point_mass_hits_a_hertzian_wall():
    """F = k delta^(3/2): largest penetration (5 m v0^2 / 4k)^(2/5) from the energy, contact time
    2 (delta_max / v0) int_0^1 (1 - x^(5/2))^(-1/2) dx = 2.9432 delta_max / v0, elastic rebound."""
    from scipy.integrate import quad

    m, k, v0 = 2.0, 1e10, 3.0
    dmax = (5 * m * v0**2 / (4 * k)) ** 0.4
    tc = 2 * dmax / v0 * quad(lambda x: 1 / np.sqrt(1 - x**2.5), 0, 1)[0]
    duration, rebound, depth = _bounce(lambda x, v: penalty_force(x, v, k, 0.0, 1.5), m, v0, tc / 400, 4000)
    assert depth == pytest.approx(dmax, rel=1e-4)
    assert duration == pytest.approx(tc, rel=5e-3)
    assert rebound == pytest.approx(-v0, rel=1e-6)


def test_friction_coefficient_law():
    assert friction_coefficient(500.0, 0.1, 0.01, 0.1, 1.0) == pytest.approx(0.01)
    assert friction_coefficient(-500.0, 0.1, 0.01, 0.1, 1.0) == pytest.approx(-0.01)
    assert abs(friction_coefficient(0.0, 0.1, 0.01, 0.1, 1.0)) == 0.0
    expected = (0.01 + 0.09 * np.exp(-0.3)) * np.tanh(3.0)
    assert friction_coefficient(0.3, 0.1, 0.01, 0.1, 1.0) == pytest.approx(expected, rel=1e-12)


def test_filler_skates_or_cuts_and_ploughs():
    """Section 4: a tip skates on the lining if its stiffness k_f < 2 tau c (elastic force k_f eps) and
    cuts it otherwise (force 2 tau eps c); a cutting tip ploughs with the torque of Eq. (23),
    1/2 rho_c (Omega R cos b)^2 (F_a / 2 tau) cos b R."""
    tau, c = 5e6, 0.35
    assert filler_force(0.01, 1e6, tau, c) == (pytest.approx(1e4), False)
    assert filler_force(0.01, 1e8, tau, c) == (pytest.approx(2 * tau * c * 0.01), True)
    assert filler_force(-0.01, 1e8, tau, c) == (0.0, False)
    w, R, b, rho, f = 314.0, 1.5, np.radians(60), 500.0, 3e4
    expected = 0.5 * rho * (w * R * np.cos(b)) ** 2 * (f / (2 * tau)) * np.cos(b) * R
    assert plough_torque(f, w, R, b, rho, tau) == pytest.approx(expected, rel=1e-12)


def test_cutting_the_lining_is_independent_of_the_step():
    """A lining stiff enough to be cut (K_rub = 200 MN/m: 14 MN/m per tip > 2 tau c = 3.5 MN/m): the
    tips cut grooves that stay (wear), plough only while cutting, and the mean cutting force and
    ploughing torque do not depend on the time step (each tip cuts against the groove of the blades
    before it, not against its own last step)."""
    from pipeline.stages.transient import simulate
    from tests.conftest import compose_config

    out = []
    for step in ("2e-5", "1e-5"):
        cfg = compose_config(["stage=transient", "clearance=5", "rub=filler_20", "rub.filler_stiffness=2e8",
                              "transient.duration=0.15", "integrator=rk4", f"integrator.step={step}",
                              "transient.decimate=1"])
        res = simulate(cfg, progress=False).result
        cutting = res.tips.cutting > 0
        assert cutting.any() and res.wear.max() > 0.01
        plough = res.tips.plough_torque
        assert (plough[~cutting] == 0).all() and (plough[cutting] > 0).any()
        out.append((res.tips.filler[cutting].mean(), plough.sum(axis=1).mean()))
    np.testing.assert_allclose(out[1], out[0], rtol=2e-2)


def test_run_down_matches_a_converged_scipy_reference(undamped_rotor):
    """Constant deceleration with the blade-loss unbalance: the compiled RK4 run against DOP853 at
    tight tolerances on the matrix form of the same equations."""
    rotor = undamped_rotor
    r, br = _small(rotor)
    decel = 300.0
    unb = transient.Unbalances(loss_moment=10.0, loss_angle=np.pi)
    tm = _model(br, r, transient.SpeedProfile("constant_deceleration", deceleration=decel), unbalances=unb)
    y0 = np.zeros(2 * tm.size + 2)
    y0[-1] = W0
    res = _run(tm, y0, 0.15, 1e-5, decimate=100)
    sol = solve_ivp(lambda t, y: _matrix_rhs(br, t, y, -decel, 10.0, np.pi), (0, 0.15), y0, method="DOP853",
                    rtol=1e-10, atol=1e-12, t_eval=res.time)
    ref = sol.y[: br.index.shaft].T @ br.ops.centre.T
    ours = res.disk_centre()
    assert np.abs(ours - ref).max() < 1e-4 * np.abs(ref).max()


def test_peak_moves_below_critical_on_run_down_and_above_on_run_up(rotor):
    """Kammer & Schlack: the resonance peak of a decelerating rotor comes below the critical speed,
    of an accelerating one above (first forward critical of the small rotor)."""
    from solvers import modal

    r, br = _small(rotor, count=4, m=2, n=1)
    crit = modal.critical_speeds(br.linear_model("coleman"), 3000 * np.pi / 30, "forward", 1)[0][1]
    rate = 400.0
    peaks = {}
    for sign in (+1, -1):
        start = crit + sign * 60.0
        speed = transient.SpeedProfile("constant_deceleration", deceleration=sign * rate)
        tm = _model(br, r, speed, unbalances=transient.Unbalances(residual_moment=0.1))
        y0 = transient.steady_unbalance_state(br, start, 0.1)
        res = _run(tm, y0, 120.0 / rate, 2e-5, decimate=20)
        rad = np.hypot(*res.disk_centre().T)
        peaks[sign] = res.speed()[np.argmax(rad)]
    assert peaks[+1] < crit < peaks[-1]


def test_divergence_stops_the_run_with_its_data(rotor):
    r, br = _small(rotor)
    tm = _model(br, r, unbalances=transient.Unbalances(loss_moment=500.0))
    y0 = np.zeros(2 * tm.size + 2)
    y0[-1] = W0
    res = _run(tm, y0, 1.0, 2e-5, decimate=10, divergence_limit=0.05)
    assert res.status == "diverged" and res.time[-1] < 1.0
    assert res.events[-1]["kind"] == "diverged"
    assert np.all(np.isfinite(res.state))


def _component_amplitudes(res, frequency: float) -> tuple[np.ndarray, np.ndarray]:
    """(window centres [s], amplitudes [m]) of the disk-centre motion's component at ``frequency``
    [rad/s] (backward whirl for a positive value: the e^{-i w t} part of u + iv), in half-second windows
    from 0.5 s on."""
    c = res.disk_centre()
    q, t = c[:, 0] + 1j * c[:, 1], res.time
    centres, amps = [], []
    for a in np.arange(0.5, t[-1] - 0.45, 0.5):
        sel = (t >= a) & (t < a + 0.5)
        centres.append(a + 0.25)
        amps.append(np.abs(np.mean(q[sel] * np.exp(1j * frequency * t[sel]))))
    return np.array(centres), np.array(amps)


def _component_growth(res, frequency: float) -> float:
    """Growth rate [1/s] of the component at ``frequency`` [rad/s]: a line through its log amplitudes."""
    centres, amps = _component_amplitudes(res, frequency)
    return float(np.polyfit(centres, np.log(amps), 1)[0])


#: Fig. 16's 360 deg rub on the paper's model and undamped bearings (a 6 s run: the comparison of the
#: transient with the eigenvalue holds for any discretisation)
FULL_RUB = ["+experiment=[paper,full_rub]", "bearing=rolling_element_paper"]


def _full_rub_eigenvalue():
    """The least stable eigenvalue of the multi-blade model with the 360 deg rub's skew friction terms
    (K_rub, mu_dyn of +experiment=full_rub) at 3000 rpm, and the composed config."""
    from dataclasses import replace as rep

    from pipeline.build import discretisation_from, linear_model, rotor_from
    from solvers import modal, stability
    from tests.conftest import compose_config

    cfg = compose_config(FULL_RUB)
    rotor = rotor_from(cfg)
    base = linear_model(rotor, rep(discretisation_from(cfg), blade_angles="coleman"))
    stiffness, count = float(cfg.rub.filler_stiffness), rotor.blades.count
    preload = 2 * stiffness / count * -float(cfg.rub.filler_gap)
    model = stability.with_full_rub(base, stiffness, float(cfg.rub.friction_dynamic), preload,
                                    cfg.rub.tip_position == "complete")
    ms = modal.modes(model, W0)
    k = int(np.argmax(ms.eigenvalues.real))
    return ms.eigenvalues[k], ms.whirl[k] < 0


@functools.lru_cache(maxsize=1)
def _full_rub_run():
    """The 6 s transient of +experiment=full_rub (run once for the tests that compare with it)."""
    from pipeline.stages.transient import simulate
    from tests.conftest import compose_config

    return simulate(compose_config(FULL_RUB), progress=False).result


def test_full_rub_instability_grows_in_the_time_domain_as_the_eigenvalue_says():
    """Fig. 16 cross-check: at constant 3000 rpm with a 360 deg rub (K_rub = 10 MN/m, mu = 0.01) on the
    paper's undamped bearings, the backward-whirl component of the disk motion in the compiled transient
    grows at the rate of the unstable eigenvalue of the multi-blade model with the skew friction terms
    (within 25 %)."""
    lam, backward = _full_rub_eigenvalue()
    assert lam.real > 0 and backward
    assert _component_growth(_full_rub_run(), lam.imag) == pytest.approx(lam.real, rel=0.25)


def _radius_growth(res) -> float:
    """Largest disk-centre radius in the last second over that in the first."""
    r, t = np.hypot(*res.disk_centre().T), res.time
    return float(r[t > t[-1] - 1.0].max() / r[t < 1.0].max())


@pytest.mark.slow  # a second 6 s run (python -m pytest -m slow)
def test_local_rub_rides_through_where_the_full_rub_grows():
    """Section 8.1: 'an occasional hard local rub against the case may not be destabilizing'. The same
    rotor, speed and nominal unbalance as the 360 deg rub, with the rigid case at 0.5 mm (inside the
    0.58 mm nominal orbit: the tips on the heavy side rub every revolution): the orbit stays bounded
    (its largest radius in the last second within 25 % of the first second's; measured 3-12 %) and the
    backward whirl, which the 360 deg rub drives from 25 to 110 um (growing at the eigenvalue's rate,
    the test above), ends below a third of that (measured 6-23 um). The local rub's contacts make its backward
    component erratic, not exponential: a growth rate fitted to it moves between 0.1 and 0.4 1/s with
    a change of the step or of the round-off, so it is compared by amplitude, not by rate."""
    from pipeline.stages.transient import simulate
    from tests.conftest import compose_config

    lam, _ = _full_rub_eigenvalue()
    full = _full_rub_run()
    res = simulate(compose_config(FULL_RUB + ["rub=air_gap", "clearance=0.05"]), progress=False).result
    assert res.status == "ok" and res.tips.force.sum(axis=1).max() > 1e5
    assert _radius_growth(res) < 1.25
    assert _component_amplitudes(res, lam.imag)[1][-1] < _component_amplitudes(full, lam.imag)[1][-1] / 3.0


def _lagrangian(br, theta):
    """M, N1, P2, K (stiffness incl. bearings, blades' strain) and g of the fixed-frame Lagrangian
    L = 1/2 qd'M qd + W qd'N1 q + 1/2 W^2 q'P2 q - 1/2 q'K q + W^2 g.q at rotor angle theta (complex
    allowed, for the complex step), assembled blade by blade from coupling.blade_lagrangian."""
    from solvers.coupling import blade_angles, blade_lagrangian

    idx, forms = br.index, br.forms
    n, ns = idx.size, idx.shaft
    dtype = complex if np.iscomplexobj(theta) else float
    m, n1, p2, k = (np.zeros((n, n), dtype=dtype) for _ in range(4))
    g = np.zeros(n, dtype=dtype)
    m[:ns, :ns] = br.base.mass
    k[:ns, :ns] = br.base.stiffness
    f = slice(0, ns)
    for j, th in enumerate(blade_angles(idx.count, theta)):
        b = blade_lagrangian(br.ops, forms, th)
        x = idx.blade(j)
        m[f, f] += b.mass_ff
        m[x, f] += b.mass_xf
        m[f, x] += b.mass_xf.T
        m[x, x] += forms.mass
        n1[f, f] += b.gyro_ff
        n1[f, x] += b.gyro_fx
        n1[x, f] += b.gyro_xf
        p2[f, f] += b.spin_ff
        p2[x, f] += b.spin_xf
        p2[f, x] += b.spin_xf.T
        p2[x, x] -= forms.centrifugal
        k[x, x] += forms.bending
        g[f] += b.unbalance_f
    return m, n1, p2, k, g


def _contact_potential(br, q, theta, clearance: float, stiffness: float, exponent: float = 1.0):
    """Penalty potential V = sum_j k (d_j - clearance)_+^(e+1) / (e+1) of the rigid case, with the tip
    reach d_j of blade_kinematics (checked against the exact tip position in tests/test_tip_contact.py),
    and its explicit theta-derivative."""
    from solvers.blade_kinematics import TipPlace, blade_angle, reach_gradient, tip_reach

    ns = br.index.shaft
    c, s = br.ops.centre @ q[:ns], br.ops.slope @ q[:ns]
    forms, tip_radius = br.forms, 1.5
    cb, sb = np.cos(forms.stagger), np.sin(forms.stagger)
    v = dv = 0.0
    for j in range(br.index.count):
        x = q[br.index.blade(j)]
        th = blade_angle(theta, j, br.index.count)
        er, et = np.array([np.cos(th), np.sin(th)]), np.array([-np.sin(th), np.cos(th)])
        place = TipPlace(er @ c, et @ c, er @ s, et @ s, forms.tip @ x, x @ forms.geometric @ x)
        gap = tip_reach(place, tip_radius, cb, sb, True) - clearance
        if gap > 0:
            v += stiffness * gap ** (exponent + 1) / (exponent + 1)
            dv += stiffness * gap**exponent * reach_gradient(place, tip_radius, cb, sb, True).theta
    return v, dv


def _energy_balance(br, tm, res, mr, phi, free=None, clearance=0.0, stiffness=0.0, exponent=1.0):
    """Change of the energy function h (+ the contact potential) and the work done on the rotor along
    a constant-speed run: h = 1/2 qd'M qd + 1/2 q'(K - W^2 P2) q - W^2 g.q, whose rate is the power of
    the unbalance, the damping and circulatory forces, the friction and the drive (-W dL/dtheta).
    ``free``: the same model without friction; the friction's generalised force is M (a - a_free)."""
    n = tm.size
    h_theta = 1e-30
    energy, power, friction = [], [], []
    for t, y in zip(res.time, res.state):
        q, qd, theta = y[:n], y[n:2 * n], y[2 * n]
        m, n1, p2, k, g = _lagrangian(br, theta)
        v, dv = _contact_potential(br, q, theta, clearance, stiffness, exponent) if stiffness else (0.0, 0.0)
        energy.append(0.5 * qd @ m @ qd + 0.5 * q @ (k - W0**2 * p2) @ q - W0**2 * g @ q + v)
        # explicit theta-derivative of L by the complex step (and of -V)
        mc, n1c, p2c, _, gc = _lagrangian(br, theta + 1j * h_theta)
        dl = (0.5 * qd @ mc @ qd + W0 * qd @ n1c @ q + 0.5 * W0**2 * q @ p2c @ q + W0**2 * gc @ q).imag / h_theta
        drive = -W0 * (dl - dv)
        ang = theta + phi
        fu = mr * W0**2 * np.array([np.cos(ang), np.sin(ang)])
        unb = fu @ (br.ops.centre @ qd[: tm.ns])
        damp = -qd[: tm.ns] @ (br.base.damping @ qd[: tm.ns]) - W0 * qd[: tm.ns] @ (br.base.circulatory @ q[: tm.ns])
        fr = 0.0
        if free is not None:
            a, _ = transient.rhs(tm, t, y)
            a0, _ = transient.rhs(free, t, y)
            fr = (m @ (a[n:2 * n] - a0[n:2 * n])) @ qd
        friction.append(fr)
        power.append(drive + unb + damp + fr)

    def integral(p):
        p = np.asarray(p)
        return np.concatenate([[0.0], np.cumsum(0.5 * (p[1:] + p[:-1]) * np.diff(res.time))])

    energy = np.array(energy)
    return energy - energy[0], integral(power), integral(friction)


def _damped_small(rotor, blade_modes=1):
    r, _ = _small(rotor)
    brs = tuple(replace(b, damping=np.eye(2) * 2e4) if i else b for i, b in enumerate(r.bearings))
    r = replace(r.with_bearings(brs), shaft=replace(r.shaft, internal_damping_ratio=0.01))
    basis = BladeBasis("geometric", 1.0, blade_modes)
    return r, assemble_bladed_rotor(r, ShaftBasis("paper", r.shaft.length, 2), basis)


def test_energy_balance_of_the_full_model(rotor):
    """Constant speed, blade-loss unbalance, bearing and internal damping, no contact: the energy
    function changes by the work of the unbalance, the damping, the circulatory forces and the drive,
    within 1 %."""
    r, br = _damped_small(rotor)
    mr, phi = 10.0, 0.4
    tm = _model(br, r, unbalances=transient.Unbalances(loss_moment=mr, loss_angle=phi))
    y0 = np.zeros(2 * tm.size + 2)
    y0[-1] = W0
    res = _run(tm, y0, 0.12, 1e-5, decimate=2)
    change, work, _ = _energy_balance(br, tm, res, mr, phi)
    assert np.abs(change).max() > 0
    np.testing.assert_allclose(change, work, atol=1e-2 * np.abs(change).max())


@pytest.mark.parametrize("k, exponent, method, modes", [pytest.param(1e9, 1.0, "rk4", 2, marks=pytest.mark.slow),
                                                        (1e9, 1.0, "rk43", 2), (1e9, 1.0, "rk43", 0),
                                                        pytest.param(2e10, 1.5, "rk4", 2, marks=pytest.mark.slow)])
def test_energy_balance_with_contact_and_friction(rotor, k, exponent, method, modes):
    """The same with the rigid case 1 cm from the tips (a linear 1 GN/m or a Hertzian 2e10 N/m^1.5
    penalty: the tips hit it hard, up to 8-10 MN, the contact load enters the blades' geometric stiffness)
    and Coulomb friction (mu 0.1 static, 0.01 dynamic), the tips on the complete position (the tilted,
    displaced disk, the circular case): the energy function plus the penalty potential changes by the
    work of the unbalance, damping, friction and drive, within 1e-4 of the largest change (measured 8e-6
    and 7e-6, every step sampled: the trapezoid rule over the kinks of the contact sets the residual);
    the friction work on the lateral motion is not zero, and the contact is the conservative -grad V of
    the penalty potential. The same with the error-controlled rk43 (its ceiling the same step, its samples
    every step ceiling by dense output, so that the trapezoid rule sees the same points), and with rigid blades
    (no blade functions: ``model.blades=rigid``), whose rigid tips hit the case."""
    r, br = _damped_small(rotor, blade_modes=modes)
    mr, phi, clearance = 10.0, 0.4, 0.01
    unb = transient.Unbalances(loss_moment=mr, loss_angle=phi)
    case = dict(clearance=clearance, case_stiffness=k, case_exponent=exponent)
    tm = _model(br, r, unbalances=unb, **case)
    free = _model(br, r, unbalances=unb, friction_static=0.0, friction_dynamic=0.0, **case)
    y0 = np.zeros(2 * tm.size + 2)
    y0[-1] = W0
    res = _run(tm, y0, 0.04, 2.5e-6, method, decimate=1)
    loads = res.tips.force.sum(axis=1)
    assert res.status == "ok" and loads.max() > (5e6 if modes else 2e6)  # rigid tips: 3.5 MN
    applied = tm.kernel.contact.tip_stiffness  # the case in series with the blade's axial stiffness (linear law)
    change, work, friction = _energy_balance(br, tm, res, mr, phi, free, clearance, applied, exponent)
    np.testing.assert_allclose(change, work, atol=1e-4 * np.abs(change).max())
    assert np.abs(friction).max() > 1e-3 * np.abs(change).max()


def _run_down_energy(br, tm, res, mr, phi, offset, polar, gas):
    """Change of the rotor's energy H = T2 + V with the spin a coordinate (T2 = 1/2 qd'M qd + W qd'N1 q +
    1/2 W^2 q'P2 q + W^2 g.q + 1/2 J W^2 + W m_r e_t.(c' + offset phi'), V = 1/2 q'K q) and the work of
    the damping, circulatory forces and gas torque -gas W^2 along a torque-balance run-down."""
    n, ns = tm.size, tm.ns
    energy, power = [], []
    for y in res.state:
        q, qd, theta, w = y[:n], y[n:2 * n], y[2 * n], y[2 * n + 1]
        m, n1, p2, k, g = _lagrangian(br, theta)
        ang = theta + phi
        et = np.array([-np.sin(ang), np.cos(ang)])
        unb = mr * w * et @ (br.ops.centre @ qd[:ns] + offset * br.ops.slope @ qd[:ns])
        energy.append(0.5 * qd @ m @ qd + w * qd @ n1 @ q + 0.5 * w**2 * q @ p2 @ q + w**2 * g @ q
                      + 0.5 * polar * w**2 + unb + 0.5 * q @ k @ q)
        damp = -qd[:ns] @ (br.base.damping @ qd[:ns]) - w * qd[:ns] @ (br.base.circulatory @ q[:ns])
        power.append(damp - gas * w * abs(w) * w)
    energy, power = np.array(energy), np.array(power)
    work = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(res.time))])
    return energy - energy[0], work


def test_spin_reaction_closes_the_run_down_energy_balance(rotor):
    """Torque-balance run-down after a blade loss (no drive, gas torque ~ W^2): with
    ``spin_reaction`` the spin pays for the lateral vibration the unbalance drives, and the energy of
    rotor and spin changes by the work of damping and gas torque within 1 % (the blades' and the
    tilt's own reactions on the spin, quadratic in the lateral motion, are the rest: 0.24 % here);
    without it the balance is off by more than 5 % (the unbalance works on the lateral motion for
    free). The reaction also makes the rotor run down faster through the resonance."""
    r, br = _damped_small(rotor, blade_modes=2)
    r = replace(r, speed=W0)
    mr, phi, offset, gas = 3.0, 0.4, 0.125, 1.5e5 / W0**2
    polar = transient.rotor_polar_inertia(br, r)
    errors, speeds = [], []
    for reaction in (True, False):
        speed = transient.SpeedProfile("torque_balance", gas_torque=1.5e5, spin_reaction=reaction)
        unb = transient.Unbalances(loss_moment=mr, loss_angle=phi, axial_offset=offset)
        tm = _model(br, r, speed, unbalances=unb)
        y0 = np.zeros(2 * tm.size + 2)
        y0[-1] = W0
        res = _run(tm, y0, 0.4, 1e-5, decimate=4)
        change, work = _run_down_energy(br, tm, res, mr, phi, offset, polar, gas)
        errors.append(np.abs(change - work).max() / np.abs(change).max())
        speeds.append(res.speed()[-1])
    assert errors[0] < 1e-2 < 5e-2 < errors[1]
    assert speeds[0] < speeds[1]


@pytest.mark.slow  # the step's convergence is also held by tests/test_stepping.py and the convergence table
def test_halving_the_step_changes_peaks_by_less_than_one_percent():
    """2 cm clearance (the disk is held by the rub): peak contact load and peak disk movement at the
    default step and at half of it agree within 1 %."""
    from pipeline.stages.transient import simulate, summary_row
    from tests.conftest import compose_config

    out = []
    for step in ("2e-5", "1e-5"):
        cfg = compose_config(["stage=transient", "clearance=2", "transient.duration=0.3", "integrator=rk4",
                                      f"integrator.step={step}"])
        sim = simulate(cfg, progress=False)
        res = sim.result
        s = summary_row(sim.summary())
        assert s["peak_contact_load"] > 1e6 and res.status == "ok"
        out.append((s["peak_contact_load"], s["peak_disk_radial"]))
    assert out[1][0] == pytest.approx(out[0][0], rel=1e-2)
    assert out[1][1] == pytest.approx(out[0][1], rel=1e-2)


def test_air_gap_free_movement_after_the_loss_is_the_papers_order():
    """Paper (Section 8.1, Figs. 9-10): the free radial movement of the disk centre after the loss
    'wants to be 12 cm'; the first peak comes at 450 m/s tip speed (2865 rpm) and the run-down peak
    below the 44.49 Hz (2669.5 rpm) mode. Ours: the paper's model (+experiment=paper) run down with the
    case out of reach (the default model: docs/paper-notes.md, "The paper's choices")."""
    from pipeline.stages.transient import simulate, summary_row
    from tests.conftest import compose_config

    cfg = compose_config(["stage=transient", "clearance=100", "+experiment=paper"])
    sim = simulate(cfg, progress=False)
    res = sim.result
    s = summary_row(sim.summary())
    assert res.status == "ok" and s["peak_contact_load"] == 0.0
    assert 0.10 < s["peak_disk_radial"] < 0.15
    assert s["speed_at_peak_rpm"] < 44.49 * 60
    assert 2700 < s["speed_at_first_peak_rpm"] < 3000
    assert s["first_peak_disk_radial"] < s["peak_disk_radial"]


def _summary(overrides: list[str]) -> dict:
    from pipeline.stages.transient import simulate, summary_row
    from tests.conftest import compose_config

    cfg = compose_config(["stage=transient", *overrides])
    return summary_row(simulate(cfg, progress=False).summary())


def test_hard_rub_at_5_cm_buckles_blades_and_the_disk_passes_the_clearance():
    """Paper (Section 8.1, Figs. 10-11), the paper's model at 5 cm (+experiment=paper): the rubbing blades
    pulse-buckle (tip load beyond their rotating Euler load), the disk centre moves beyond the clearance
    (paper 6.5 cm), the total contact load is several times the unbalance force (paper 30 MN, ours about
    6 MN: see docs/paper-notes.md) and the first contact lasts a fraction of a tenth of a second (paper
    0.06 s)."""
    s = _summary(["clearance=5", "transient.duration=0.3", "+experiment=paper"])
    assert s["status"] == "ok"
    assert s["blades_beyond_critical_load"] >= 3
    assert s["max_tip_load"] > 2 * s["critical_tip_load_rotating"]
    assert 0.05 < s["peak_disk_radial"] < 0.12
    assert s["peak_contact_load"] > 3 * s["unbalance_force"]
    assert s["first_contact_time"] < 0.06
    assert 0.02 < s["first_contact_duration"] < 0.2


def test_filler_lowers_the_movement_with_the_papers_gap():
    """Fig. 9: a stiffer filler lining (K_rub = 0, 5, 10, 20 MN/m) lowers the peak disk movement, at 5 cm
    from the tips to the rigid case on the paper's model with its tip gap (+experiment=paper: 9.21, 9.07, 8.78,
    8.39 cm). With the complete tip position the linings move the peak by less than 2 % and not
    monotonically (6.65, 6.62, 6.54, 6.58 cm; docs/paper-notes.md, "The tip on the case")."""
    peaks = [_summary(["clearance=5", "transient.duration=0.3", f"rub={r}", "+experiment=paper"])
             ["peak_disk_radial"] for r in ("air_gap", "filler_5", "filler_10", "filler_20")]
    assert np.all(np.diff(peaks) < 0), peaks


def test_bearing_load_is_the_bearing_stiffness_times_its_displacement():
    """On the undamped rolling-element bearings the recorded load of each bearing is k |(u, v)| at
    the bearing (Fig. 8 shows v at bearing 3); the recorded displacement is the shaft's there."""
    from pipeline.stages.transient import simulate, timeseries_table
    from tests.conftest import compose_config

    cfg = compose_config(["stage=transient", "bearing=rolling_element", "clearance=5", "transient.duration=0.05"])
    sim = simulate(cfg, progress=False)
    ts, _ = timeseries_table(sim.result)
    for b in sim.rotor.bearings:
        k = b.stiffness[0, 0]
        radial = np.hypot(ts[f"bearing_u_{b.name}"], ts[f"bearing_v_{b.name}"]).to_numpy()
        np.testing.assert_allclose(ts[f"bearing_load_{b.name}"], k * radial, rtol=1e-9, atol=1e-9 * k * radial.max())
        assert radial.max() > 0


def test_a_bearing_beyond_its_capacity_fails_and_is_removed():
    """Section 7: a bearing whose load exceeds its capacity fails at that instant and is out of the
    analysis from then on: one bearing_failure event at the first sample beyond the capacity, no load
    afterwards, and the shaft there moves more than with the bearing intact (6.9 against 6.4 cm)."""
    from pipeline.stages.transient import events_table, simulate, timeseries_table
    from tests.conftest import compose_config

    def run(capacity):
        cfg = compose_config(["stage=transient", "clearance=100", "transient.duration=0.1", "+experiment=paper",
                              f"bearing.b3.capacity={capacity}"])
        sim = simulate(cfg, progress=False)
        ts, _ = timeseries_table(sim.result)
        return sim, ts

    intact_sim, ts0 = run(2e7)
    failed_sim, ts = run(1e5)
    intact, failed = intact_sim.result, failed_sim.result
    ev = events_table(failed, failed_sim.summary())
    fails = ev[ev.kind == "bearing_failure"]
    assert len(fails) == 1 and fails.name.iloc[0] == "b3" and fails.value.iloc[0] > 1e5
    t_fail = fails.time.iloc[0]
    assert (ts0.bearing_load_b3 > 1e5).any() and not (intact.events and any(
        e["kind"] == "bearing_failure" for e in intact.events))
    assert ts.bearing_load_b3[ts.time <= t_fail - 1e-3].max() <= 1e5 * 1.05
    assert (ts.bearing_load_b3[ts.time > t_fail] == 0).all()
    assert not failed.bearings_alive[2] and intact.bearings_alive.all()
    after = ts0.time > t_fail + 0.02
    r_failed = np.hypot(ts.bearing_u_b3, ts.bearing_v_b3)[after].max()
    r_intact = np.hypot(ts0.bearing_u_b3, ts0.bearing_v_b3)[after].max()
    assert r_failed > 1.05 * r_intact  # softer support: b3 carried 7.5 MN/m of 45 MN/m


def test_hard_rub_movement_converges_with_the_mode_counts():
    """Physics first: on the default model (Legendre shaft basis, bearings fitted for it) the 5 cm peak
    disk movement changes by less than 1 % from m = 6 to 8 shaft
    functions and from n = 6 to 8 blade functions (benchmarks/mode_study.py has the full study; the
    peak contact load is not converged in n, docs/paper-notes.md). With the complete tip position the
    movement is 6.8 cm (with the paper's gap 12 cm)."""
    def peak(*overrides):
        return _summary(["clearance=5", "transient.duration=0.2", *overrides])

    shaft = [peak(f"model.shaft_modes={m}", "model.blade_modes=4")["peak_disk_radial"] for m in (6, 8)]
    blade = [peak("model.shaft_modes=8", f"model.blade_modes={n}")["peak_disk_radial"] for n in (6, 8)]
    assert shaft[1] == pytest.approx(shaft[0], rel=1e-2)
    assert blade[1] == pytest.approx(blade[0], rel=1e-2)
    assert 0.06 < shaft[0] < 0.08


def test_explicit_unbalance_is_the_missing_blades_inertia(rotor):
    """The explicit blade-loss unbalance m_r (W^2 e_r - W' e_t) equals, on the shaft, what removing
    the blade's mass leaves from the blades' own Lagrangian (the full set's rigid-blade terms sum to
    zero): m_r = int rhoA (r+s) of the blade, at the lost blade's angle + pi, for W' of either sign."""
    r, br = _small(rotor, count=6)
    lost, theta, w = 2, 0.37, 250.0
    missing = replace(br, present=tuple(j != lost for j in range(6)))
    ns = br.index.shaft
    p = missing.parts(theta)
    ang = theta + 2 * np.pi * (lost + 1) / 6 + np.pi  # opposite the lost blade (blade j at theta_j)
    for wdot in (-400.0, 300.0):
        from_blades = (w**2 * p.spin_load + wdot * p.accel_load)[:ns]
        fu = br.forms.radius_first * np.array([w**2 * np.cos(ang) + wdot * np.sin(ang),
                                               w**2 * np.sin(ang) - wdot * np.cos(ang)])
        np.testing.assert_allclose(from_blades, br.ops.centre.T @ fu, rtol=1e-10,
                                   atol=1e-10 * np.abs(from_blades).max())


def test_every_peak_is_taken_at_every_step_whatever_is_stored():
    """The summary comes from every step, not from the stored samples: at 5 cm over 0.1 s it is the same
    for decimate = 1, 10 and 1000 (to 1e-12), and equals the extremes of the run stored at every step
    (the largest disk radius, contact load, tip load and deflection, bearing loads and displacements, the
    first contact and its duration, and the first clear peak of the radius by scipy's find_peaks on the
    whole series)."""
    from scipy.signal import find_peaks

    from pipeline.stages.transient import simulate, summary_row
    from tests.conftest import compose_config

    sims = {d: simulate(compose_config(["stage=transient", "clearance=5", "transient.duration=0.1", "+experiment=paper",
                                         f"transient.decimate={d}", "integrator=rk4"]), progress=False)
            for d in (1, 10, 1000)}
    rows = {d: summary_row(sim.summary()) for d, sim in sims.items()}
    for key, value in rows[1].items():
        for d in (10, 1000):
            assert rows[d][key] == (pytest.approx(value, rel=1e-12) if isinstance(value, float) else value), key
    res, s = sims[1].result, rows[1]
    r, load = np.hypot(*res.disk_centre().T), res.tips.force.sum(axis=1)
    assert s["peak_disk_radial"] == pytest.approx(r.max(), rel=1e-12)  # hypot here, sqrt in the kernel
    assert s["time_at_peak"] == res.time[np.argmax(r)]
    assert s["peak_contact_load"] == pytest.approx(load.max(), rel=1e-12)  # summed in another order
    assert s["time_at_peak_contact"] == res.time[np.argmax(load)]
    assert s["max_tip_load"] == pytest.approx(res.tips.force.max(), rel=1e-12)
    assert s["max_tip_deflection"] == pytest.approx(np.abs(res.tips.deflection).max(), rel=1e-12)
    assert s["peak_bearing_load_b3"] == pytest.approx(res.bearing_load[:, 2].max(), rel=1e-12)
    assert s["peak_bearing_displacement_b3"] == pytest.approx(np.hypot(*res.bearing_displacement()[:, 2].T).max(),
                                                             rel=1e-12)
    touching = np.flatnonzero(load > 0)
    assert s["first_contact_time"] == res.time[touching[0]]
    after = np.flatnonzero((res.time > res.time[touching[0]]) & (load <= 0))
    assert s["first_contact_duration"] == pytest.approx(res.time[after[0]] - res.time[touching[0]], rel=1e-12)
    peaks, _ = find_peaks(r, prominence=0.1 * r.max())
    assert s["first_peak_disk_radial"] == pytest.approx(r[peaks[0]], rel=1e-12)
    assert s["time_at_first_peak"] == res.time[peaks[0]]
    assert len(sims[1000].result.time) == 6  # 0 and every 1000th of the 5000 steps, the last among them


def test_the_last_step_is_stored():
    """A step count that the decimation does not divide still stores the last step, and the summary ends
    there: 505 steps of 20 us, every 10th stored."""
    from pipeline.stages.transient import simulate
    from tests.conftest import compose_config

    sim = simulate(compose_config(["stage=transient", "integrator=rk4", "transient.duration=0.0101",
                                   "transient.decimate=10",
                                   "integrator.step=2e-5"]), progress=False)
    assert sim.result.steps == 505 and len(sim.result.time) == 52
    assert sim.result.time[-1] == pytest.approx(505 * 2e-5, rel=1e-12)
    assert sim.summary().time_end == sim.result.time[-1]


def test_euler_load_events_mark_each_blade_past_its_rotating_euler_load(rotor):
    """The events table records an euler_load event for each blade the first time in a contact that
    its load passes the blade's rotating Euler load (the 1 cm hard rub: tips up to several MN, P_cr
    0.48 MN): exactly the blades whose peak tip load is beyond it, each event inside a contact and
    its value beyond P_cr."""
    r, br = _damped_small(rotor, blade_modes=2)
    unb = transient.Unbalances(loss_moment=10.0, loss_angle=0.4)
    tm = _model(br, r, unbalances=unb, clearance=0.01)
    y0 = np.zeros(2 * tm.size + 2)
    y0[-1] = W0
    res = _run(tm, y0, 0.04, 2.5e-6, decimate=10)
    p_cr = tm.kernel.contact.euler_load
    assert p_cr == pytest.approx(transient.summarise(res, tm_case(tm), r, br.forms).critical_tip_load_rotating)
    euler = [e for e in res.events if e["kind"] == "euler_load"]
    assert euler and all(e["value"] > p_cr for e in euler)
    assert {e["index"] for e in euler} == set(np.flatnonzero(res.peaks.tip_load > p_cr))
    for e in euler:
        starts = [s["time"] for s in res.events if s["kind"] == "contact_start" and s["index"] == e["index"]]
        assert starts and min(starts) <= e["time"]


def test_a_full_event_store_keeps_the_first_events_and_counts_the_rest(rotor, monkeypatch):
    """The 1 cm hard rub with a store of 5 event rows: the first 5 events of the full run are kept, the others
    counted as dropped (as many as the full run has beyond 5), and the peaks are those of the full run."""
    run_module = importlib.import_module("solvers.transient.run")  # the module (the package exports its run())

    r, br = _damped_small(rotor, blade_modes=2)
    tm = _model(br, r, unbalances=transient.Unbalances(loss_moment=10.0, loss_angle=0.4), clearance=0.01)
    y0 = np.zeros(2 * tm.size + 2)
    y0[-1] = W0
    full = _run(tm, y0, 0.02, 2.5e-6, decimate=10)
    monkeypatch.setattr(run_module, "EVENT_CAPACITY", 5)
    small = _run(tm, y0, 0.02, 2.5e-6, decimate=10)
    assert full.events_dropped == 0 and len(full.events) > 5
    assert small.events == full.events[:5] and small.events_dropped == len(full.events) - 5
    assert small.peaks.contact_load[0] == full.peaks.contact_load[0]


def tm_case(tm):
    """A RubCase with the model's clearance (for ``summarise``)."""
    return transient.RubCase(clearance=tm.kernel.contact.clearance)


def _transit_peak(signal, step, window):
    """The largest transit average of ``signal`` (sampled every ``step`` [s]) over ``window`` [s], through
    the loop's own ring (``events.transit_average``)."""
    from solvers.transient.events import transit_average
    from solvers.transient.structures import new_peaks

    peaks = new_peaks(1, 1, 4, window, int(window / step) + 3)
    return max(transit_average(peaks, k * step, float(f)) for k, f in enumerate(signal))


@pytest.mark.parametrize("pulse", [0.4, 10.0])
def test_transit_average_of_a_pulse_is_its_closed_form(pulse):
    """The transit-averaged load of a sin^2 pulse of length T: T / (2 tau) for a pulse shorter than the
    window tau (its impulse over tau), 1/2 + T / (2 pi tau) sin(pi tau / T) for a longer one (the window
    centred on its crest); a window of 100.37 steps (its fractional part taken), and the same at 3x the
    step; a constant load averages to itself."""
    tau = 1.0
    for step in (tau / 100.37, 3 * tau / 100.37):
        length = round(pulse / step) * step  # the pulse on the samples: the trapezoid rule is exact on it
        exact = (length / (2 * tau) if length < tau else
                 0.5 + length / (2 * np.pi * tau) * np.sin(np.pi * tau / length))
        t = np.arange(0.0, length + 3 * tau, step)
        signal = np.where(t < length, np.sin(np.pi * t / length) ** 2, 0.0)
        assert _transit_peak(signal, step, tau) == pytest.approx(exact, rel=1e-4 if pulse > tau else 1e-12)
    assert _transit_peak(np.full(400, 7.5), tau / 100.37, tau) == pytest.approx(7.5, rel=1e-12)
    assert _transit_peak(np.full(5, 7.5), 2.0 * tau, tau) == 7.5  # a window shorter than the step


@pytest.mark.parametrize("blade_model", ["modal", "exact"])
def test_a_lost_blade_has_no_tip_deflection_after_its_loss(blade_model):
    """A blade removed at 0.01 s (``transient.remove_blade``) reports its tip's deflection until the loss
    and 0 after it, on both blade models (its own coordinates keep the rate of the loss, their
    accelerations zero: reporting them would show a tip that is not there), so the per-blade peak is the
    one before the loss; the other blades go on deflecting."""
    from pipeline.stages.transient import simulate
    from tests.conftest import compose_config

    sim = simulate(compose_config(["stage=transient", "clearance=12", "transient.duration=0.03",
                                   "transient.loss_time=0.01", "transient.remove_blade=true",
                                   f"model.blade_model={blade_model}"]), progress=False)
    res = sim.result
    lost = int(res.model.kernel.unbalance.removed_blade)
    assert lost >= 0
    before, after = res.time < 0.01, res.time > 0.01
    deflection = res.tips.deflection
    assert np.abs(deflection[before, lost]).max() > 0.0
    assert np.all(deflection[after, lost] == 0.0)
    others = np.delete(deflection[after], lost, axis=1)
    assert np.abs(others).max() > 0.0
