"""Stability: Jeffcott onset, damped Mathieu tongue (harmonic balance vs Floquet), conservative
spectrum, continuous mode tracking, and the paper's stability claims on the default rotor."""

from __future__ import annotations

import numpy as np
import pytest

from solvers import modal, stability, xy
from solvers.bases import ShaftBasis
from solvers.system import LinearModel, assemble_shaft_disk


def jeffcott(mass=1.0, wn=10.0, c_ext=0.2, c_int=0.5) -> LinearModel:
    """Jeffcott rotor: rotating (internal) damping c_i and stationary damping c_e."""
    basis = ShaftBasis("paper", 1.0, 1, include_translation=False)
    one = np.ones((1, 1))
    zero = np.zeros((2, 2))
    return LinearModel(names=("U_1", "V_1"), mass=mass * np.eye(2), damping=(c_ext + c_int) * np.eye(2),
                       gyroscopic=zero, stiffness=mass * wn**2 * np.eye(2), spin_stiffness=zero,
                       circulatory=c_int * xy.cross_planes(one), torque_stiffness=zero, axial_stiffness=zero,
                       basis=basis)


@pytest.mark.parametrize("c_ext,c_int", [(0.2, 0.5), (0.05, 0.5), (0.5, 0.2)])
def test_jeffcott_internal_damping_onset(c_ext, c_int):
    model = jeffcott(c_ext=c_ext, c_int=c_int)
    grid = np.linspace(0.0, 60.0, 31)
    found = stability.boundaries(lambda w: stability.min_log_decrement(model, w), grid)
    assert len(found) == 1 and found[0][1] == "destabilising"
    assert found[0][0] == pytest.approx(10.0 * (1 + c_ext / c_int), rel=1e-3)


def _mathieu_rates(delta, eps, c=0.02):
    args = (np.eye(1), c * np.eye(1), delta * np.eye(1), -eps * np.eye(1), 1.0)
    return stability.hill_growth_rate(*args, harmonics=10), stability.floquet_growth_rate(*args)


@pytest.mark.parametrize("eps", [0.1, 0.2, 0.3])
def test_damped_mathieu_first_tongue_harmonic_balance_vs_floquet(eps):
    """x'' + c x' + (delta + eps cos t) x = 0: the boundaries of the first tongue (delta ~ 1/4) from
    harmonic balance agree with Floquet multipliers within 0.5 %; small-eps theory 1/4 -+ eps/2."""
    def edge(method, lo, hi):
        return stability.boundaries(lambda d: _mathieu_rates(d, eps)[method], [lo, hi])[0][0]

    hb = (edge(0, 0.05, 0.25), edge(0, 0.25, 0.6))
    fl = (edge(1, 0.05, 0.25), edge(1, 0.25, 0.6))
    np.testing.assert_allclose(hb, fl, rtol=5e-3)
    assert hb[0] < 0.25 < hb[1]
    assert hb[1] - hb[0] == pytest.approx(eps, rel=0.3)


def test_undamped_conservative_spectrum_is_imaginary(undamped_rotor):
    rotor = undamped_rotor
    model = assemble_shaft_disk(rotor, ShaftBasis("paper", rotor.shaft.length, 6))
    lam = modal.modes(model, 300.0).eigenvalues
    assert np.all(np.abs(lam.real) < 1e-9 * np.abs(lam.imag))


def test_mode_tracking_keeps_branches_continuous(rotor):
    model = assemble_shaft_disk(rotor, ShaftBasis("paper", rotor.shaft.length, 6))
    speeds = np.linspace(0.0, 400.0, 81)
    tr = stability.track(lambda w: model, speeds, 6)
    jumps = np.abs(np.diff(tr.frequency, axis=0))
    assert jumps.max() < 1.5  # Hz per 5 rad/s
    # whirl sense never flips along a branch once the speed is non-zero
    assert np.all(np.sign(tr.whirl[2:]) == np.sign(tr.whirl[2]))


def test_full_rub_with_friction_destabilises_backward_whirl(undamped_rotor):
    """360 deg rub (Fig. 16): mu K_rub skew terms make an undamped rotor unstable at 3000 rpm; the
    growing mode whirls backward; without friction it stays neutral."""
    rotor = undamped_rotor
    base = assemble_shaft_disk(rotor, ShaftBasis("paper", rotor.shaft.length, 6))
    speed = 100 * np.pi
    ms = modal.modes(stability.with_full_rub(base, 1e7, 0.01), speed)
    i = np.argmax(-ms.log_decrement)
    assert ms.log_decrement[i] < 0 and ms.whirl[i] < 0
    neutral = modal.modes(stability.with_full_rub(base, 1e7, 0.0), speed)
    assert np.abs(neutral.log_decrement).max() < 1e-9


def _claims_model(rotor, zeta=0.0, bearing_c=0.0, torque=0.0):
    from dataclasses import replace as rep

    from solvers.stability import rotor_with

    r = rotor_with(rotor_with(rotor_with(rotor, "internal_damping_ratio", zeta), "bearing_damping", bearing_c),
                   "torque", torque)
    return assemble_shaft_disk(r, ShaftBasis("paper", r.shaft.length, 6)), rep


def test_paper_claims_internal_and_bearing_damping(rotor):
    """Section 8.1 / 6: internal damping destabilises above the first (forward) critical speed;
    bearing damping moves the onset up."""
    base, _ = _claims_model(rotor)
    crit = modal.critical_speeds(base, 400.0, "forward", 1)[0][1]
    grid = np.linspace(20.0, 600.0, 59)
    onset = {}
    for c in (0.0, 1e4):
        model, _ = _claims_model(rotor, zeta=0.005, bearing_c=c)
        found = stability.boundaries(lambda w, model=model: stability.min_log_decrement(model, w, 8), grid)
        onset[c] = found[0][0]
    assert onset[0.0] == pytest.approx(crit, rel=1e-4)
    assert onset[1e4] > 1.5 * onset[0.0]


def test_an_axial_torque_destabilises_the_undamped_rotor_either_way_and_damping_holds_the_drive(rotor):
    """An axial end torque is circulatory (no potential): on the undamped rotor at 3000 rpm it makes a mode
    grow whichever its sign (Ziegler's torqued shaft), more against the spin (T < 0, the fan's load torque)
    than with it; bearing damping (2e4 N s/m) then holds the driving torque (T > 0) but not the load
    torque. (Section 8.1 says the opposite of the last point; with the paper's end term of Eq. 29, which
    the torqued rod's statics refute (tests/test_sign_flips.py), the model agreed with it.)"""
    speed = 100 * np.pi

    def least(torque, c):
        return stability.min_log_decrement(_claims_model(rotor, bearing_c=c, torque=torque)[0], speed, 8)

    assert least(1e5, 0.0) < 0 and least(-1e5, 0.0) < least(1e5, 0.0)
    assert least(1e5, 2e4) > 0 > least(-1e5, 2e4)


def test_equation_38_parts_have_the_papers_symmetries(rotor):
    """M, K_S, B_1 symmetric; C_G, K_I skew (Eq. 38). B_2 (torque) is not purely skew: its symmetric
    part is 1/2 W'(l) W'(l)^T between the planes, that of the axial end torque (int W_n'' W_m' + its
    transpose = W_n'(l) W_m'(l) by parts; docs/paper-notes.md)."""
    from dataclasses import replace as rep

    from solvers.bases import BladeBasis
    from solvers.system import assemble_bladed_rotor, equation_38

    r = rep(rotor, shaft=rep(rotor.shaft, internal_damping_ratio=0.01, torque=1e4))
    model = assemble_bladed_rotor(r, ShaftBasis("paper", r.shaft.length, 4), BladeBasis("geometric", 1.0, 2)) \
        .linear_model("frozen")
    p = equation_38(model, 300.0)

    def sym(a):
        return np.abs(a - a.T).max() <= 1e-9 * max(np.abs(a).max(), 1e-300)

    def skew(a):
        return np.abs(a + a.T).max() <= 1e-9 * max(np.abs(a).max(), 1e-300)

    assert sym(p.M) and sym(p.K_S) and sym(p.B_1) and sym(p.C_D)
    assert skew(p.C_G) and skew(p.K_I)
    b2 = p.B_2
    assert not skew(b2)
    basis = model.basis
    w1 = basis.evaluate(basis.length, 1)[:, 0]
    ns = 2 * basis.size
    # symmetric part of the u-row / v-column block over the flexible functions (W(0) = W'(0) = 0)
    sym_uv = 0.5 * (b2[0:ns:2, 1:ns:2] + b2[0:ns:2, 1:ns:2].T)[1:, 1:]
    np.testing.assert_allclose(sym_uv, 0.5 * np.outer(w1, w1)[1:, 1:], rtol=1e-9, atol=1e-12)
    assert p.F.shape == (model.size, 2)


def test_tracked_branches_do_not_depend_on_the_degenerate_shapes_at_rest():
    """The default bladed rotor (Coleman) at rest has the 28 identical blades' modes of every harmonic at one
    frequency (42.80 Hz), so the eigen-solver's shapes there are any basis of that space, its round-off on the
    machine at hand. The map's tracked modes start from the branches that leave the cluster (the shapes just above
    rest, ``stability.resolved_clusters``): scrambling the degenerate shapes at rest by a random unitary mix,
    as another machine's round-off would, leaves every tracked frequency unchanged; the six branches out of the
    cluster are the lowest of its f +- k Omega at the first speed."""
    from dataclasses import replace

    from pipeline.build import discretisation_from, linear_model, rotor_from
    from tests.conftest import compose_config

    cfg = compose_config([])
    model = linear_model(rotor_from(cfg), discretisation_from(cfg))
    speeds = np.array([0.0, 200.0, 400.0]) * np.pi / 30.0
    plain = modal.modes

    def scrambled(m, w, *args, **kwargs):
        ms = plain(m, w, *args, **kwargs)
        if w != 0.0:
            return ms
        shapes = ms.shapes.copy()
        rng = np.random.default_rng(7)
        for a, b in stability.clusters(ms.frequency):
            q, _ = np.linalg.qr(rng.normal(size=(b - a, b - a)) + 1j * rng.normal(size=(b - a, b - a)))
            shapes[:, a:b] = shapes[:, a:b] @ q
        return replace(ms, shapes=shapes)

    reference = stability.track(lambda w: model, speeds, 8)
    stability.modal.modes = scrambled
    try:
        mixed = stability.track(lambda w: model, speeds, 8)
    finally:
        stability.modal.modes = plain
    assert stability.clusters(plain(model, 0.0).frequency)  # the case this guards
    np.testing.assert_allclose(mixed.frequency, reference.frequency, rtol=1e-9)
    first = plain(model, speeds[1])
    blade = (np.abs(first.frequency - 42.8) < 14 * 200 / 60 + 1.0) & (first.shaft_share < 0.5)
    leaving = np.sort(first.frequency[blade])
    np.testing.assert_allclose(np.sort(reference.frequency[1, 2:8]), leaving[:6], rtol=1e-9)


def test_a_cluster_takes_the_shapes_above_rest_only_from_its_own_span():
    """``resolved_clusters`` on a made-up set: three equal frequencies (a cluster) beside a lone mode. Above rest,
    shapes of the cluster's own span replace its degenerate ones; a lone mode that moved into one of its places
    (a shape outside the span) leaves the set at rest as it was."""
    rng = np.random.default_rng(3)

    def mode_set(freq, shapes):
        k = len(freq)
        lam = 1j * 2 * np.pi * np.asarray(freq, dtype=float)
        return modal.ModeSet(eigenvalues=lam, frequency=np.asarray(freq, dtype=float), log_decrement=np.zeros(k),
                             damping_ratio=np.zeros(k), whirl=np.zeros(k), shapes=shapes, shaft_share=np.zeros(k))

    basis = np.linalg.qr(rng.normal(size=(6, 6)))[0]
    rest = mode_set([10.0, 20.0, 20.0, 20.0], basis[:, :4])
    mix = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    own = basis[:, 1:4] @ mix
    above = mode_set([10.0, 19.9, 20.0, 20.1], np.column_stack([basis[:, 0], own]))
    np.testing.assert_allclose(stability.resolved_clusters(rest, above).shapes[:, 1:4], own)
    intruder = np.column_stack([basis[:, 0], own[:, :2], basis[:, 4]])
    moved = stability.resolved_clusters(rest, mode_set([10.0, 19.9, 20.0, 20.1], intruder))
    np.testing.assert_array_equal(moved.shapes, rest.shapes)
    assert stability.clusters(rest.frequency) == [(1, 4)]
