"""The assembled shaft-disk-bearing model: structure of the matrices and closed-form checks."""

from dataclasses import replace

import numpy as np
import pytest

from solvers import modal, xy
from solvers.bases import ShaftBasis
from solvers.disk import lumped_disk
from solvers.params import Bearing, Disk, Rotor
from solvers.system import assemble_shaft_disk


def _model(rotor, kind="paper", m=6, **kw):
    return assemble_shaft_disk(rotor, ShaftBasis(kind, rotor.shaft.length, m), **kw)


def test_matrix_structure(rotor):
    s = replace(rotor.shaft, internal_damping_ratio=0.02)
    model = _model(replace(rotor, shaft=s))
    m, g, k = model.mass, model.gyroscopic, model.stiffness
    np.testing.assert_allclose(m, m.T, atol=1e-12 * np.abs(m).max())
    assert np.linalg.eigvalsh(m).min() > 0, "M positive definite"
    np.testing.assert_allclose(g, -g.T, atol=1e-12 * np.abs(g).max())
    np.testing.assert_allclose(k, k.T, atol=1e-9 * np.abs(k).max())
    np.testing.assert_allclose(model.circulatory, -model.circulatory.T, atol=1e-12 * np.abs(model.circulatory).max())
    assert np.abs(model.circulatory).max() > 0
    np.testing.assert_allclose(model.damping, model.damping.T, atol=1e-12 * np.abs(model.damping).max())


def test_coordinate_names_follow_the_paper(rotor):
    model = _model(rotor, m=2)
    assert model.names == ("U_0", "V_0", "U_1", "V_1", "U_2", "V_2")


def test_asymmetric_bearing_gives_asymmetric_stiffness(rotor):
    brs = list(rotor.bearings)
    brs[1] = replace(brs[1], stiffness=np.array([[2e7, 3e6], [-1e6, 1.5e7]]))
    model = _model(rotor.with_bearings(tuple(brs)))
    w = model.basis.evaluate(brs[1].position)[:, 0]
    expected = xy.planar(np.outer(w, w), brs[1].stiffness)
    others = _model(rotor.with_bearings(tuple(b for i, b in enumerate(brs) if i != 1))).parts.bearing_stiffness
    np.testing.assert_allclose(model.parts.bearing_stiffness - others, expected, rtol=1e-12, atol=1e-6)


@pytest.mark.parametrize("kind,m,tol", [("legendre", 4, 1e-8), ("paper", 6, 2e-2), ("paper", 24, 2e-4)])
def test_static_tip_load_through_full_assembly(rotor, kind, m, tol):
    """A tip force P on the shaft clamped at z = 0 (stiff bearing): u(l) = Pl^3/3EI, u'(l) = Pl^2/2EI."""
    clamp = (Bearing(position=0.0, stiffness=np.eye(2) * 1e16),)
    model = _model(rotor.with_bearings(clamp), kind, m)
    load = 1e4
    f = np.linalg.solve(model.stiffness, load * model.disk_load()[0])
    ell, ei = rotor.shaft.length, rotor.shaft.bending_stiffness
    assert (model.station(ell) @ f)[0] == pytest.approx(load * ell**3 / (3 * ei), rel=tol)
    assert (model.slope(ell) @ f)[0] == pytest.approx(load * ell**2 / (2 * ei), rel=max(tol, 1e-8) * 5)
    assert abs((model.station(ell) @ f)[1]) < 1e-14


def test_forward_equals_backward_at_rest(rotor):
    ms = modal.modes(_model(rotor), 0.0)
    fw = ms.frequency[ms.whirl >= 0][:4]
    bw = ms.frequency[ms.whirl < 0][:4]
    np.testing.assert_allclose(fw, bw, rtol=1e-9)
    np.testing.assert_allclose(np.abs(ms.whirl[:8]), 1.0, atol=1e-6)


def _rigid_disk_on_massless_cantilever(rotor):
    """Cantilever (clamped at 0) with no mass of its own and the fan's lumped disk at the tip."""
    body = lumped_disk(rotor.disk, rotor.blades)
    disk = Disk(mass=body.mass, diametral_inertia=body.diametral_inertia, polar_inertia=body.polar_inertia,
                axial_length=0.0, outer_radius=rotor.disk.outer_radius)
    light = rotor.shaft.with_tube(density=rotor.shaft.density * 1e-10)
    r = Rotor(shaft=light, disk=disk, blades=rotor.blades, bearings=(), unbalance=rotor.unbalance)
    basis = ShaftBasis("legendre", light.length, 2, include_translation=False)  # spans the static cubics
    return assemble_shaft_disk(r, basis, rigid_blades=False, with_bearings=False), body


def _closed_form_whirl(ei, ell, body, speed, sense):
    """Roots of det([[k11 - M w^2, k12], [k12, k22 - J_d w^2 + s J_p Omega w]]) = 0, s = +1 forward."""
    k11, k12, k22 = 12 * ei / ell**3, -6 * ei / ell**2, 4 * ei / ell
    m, jd, jp = body.mass, body.diametral_inertia, body.polar_inertia
    s = 1.0 if sense == "forward" else -1.0
    # (k11 - m w^2)(k22 - jd w^2 + s jp W w) - k12^2, as a polynomial in w
    poly = np.polymul([-m, 0.0, k11], [-jd, s * jp * speed, k22])
    poly = np.polyadd(poly, [-k12**2])
    r = np.roots(poly)
    r = np.sort(r[(np.abs(r.imag) < 1e-8 * np.abs(r)) & (r.real > 0)].real)
    return r


@pytest.mark.parametrize("rpm", [0.0, 500.0, 1500.0, 3000.0])
def test_rigid_disk_on_massless_cantilever_whirl(rotor, rpm):
    model, body = _rigid_disk_on_massless_cantilever(rotor)
    speed = rpm * np.pi / 30
    ms = modal.modes(model, speed)
    ei, ell = rotor.shaft.bending_stiffness, rotor.shaft.length
    for fam in ("forward", "backward"):
        ours = ms.frequency[modal.whirl_family(ms, fam)] * 2 * np.pi
        ref = _closed_form_whirl(ei, ell, body, speed, fam)
        np.testing.assert_allclose(ours, ref, rtol=1e-7)


def test_rigid_disk_on_massless_cantilever_critical_speed(rotor):
    """Forward synchronous whirl: (k11 - M w^2)(k22 + (J_p - J_d) w^2) = k12^2, a quadratic in w^2."""
    model, body = _rigid_disk_on_massless_cantilever(rotor)
    ei, ell = rotor.shaft.bending_stiffness, rotor.shaft.length
    k11, k12, k22 = 12 * ei / ell**3, -6 * ei / ell**2, 4 * ei / ell
    m, d = body.mass, body.polar_inertia - body.diametral_inertia
    w2 = np.roots([-m * d, k11 * d - m * k22, k11 * k22 - k12**2])
    w_ref = np.sqrt(w2[w2 > 0].max())
    crit = modal.critical_speeds(model, 3 * w_ref, "forward", count=1)
    assert crit[0][1] == pytest.approx(w_ref, rel=1e-8)


def test_unbalance_response_is_forward_circular_and_matches_complex_reduction(undamped_rotor):
    """Undamped isotropic rotor: q = u + iv obeys (K - W^2 M + W^2 G) Q = F (one complex plane),
    a reduction derived independently of the 2-plane solve; u = Re(Q e^{iWt}), v = Re(-iQ e^{iWt})."""
    rotor = undamped_rotor
    model = _model(rotor)
    ub = rotor.unbalance
    speeds = np.array([300.0, 1200.0, 2500.0]) * np.pi / 30
    f = modal.unbalance_response(model, speeds, ub.moment, 0.0, ub.axial_offset)
    mp, gp, kp = model.mass[::2, ::2], model.gyroscopic[::2, 1::2], model.stiffness[::2, ::2]
    load = model.disk_load(ub.axial_offset)[0, ::2]
    for w, fi in zip(speeds, f):
        q = np.linalg.solve(kp - w**2 * mp + w**2 * gp, ub.moment * w**2 * load)
        np.testing.assert_allclose(fi[::2], q, rtol=1e-9, atol=1e-15)
        np.testing.assert_allclose(fi[1::2], -1j * q, rtol=1e-9, atol=1e-15)


def test_first_frequencies_converge_with_shaft_modes(paper_rotor):
    """Fan rotor on its bearings (those fitted on the paper's model): modes 1-2 at rest converge as m
    grows, to the same limit for both bases. The paper's basis converges slowly (W''(l) = 0 cannot
    carry the moment of the disk's rotary inertia), the Legendre basis fast; see docs/paper-notes.md."""
    def first_two(kind, m):
        mod = _model(paper_rotor, kind, m)
        w, _ = modal.undamped_frequencies(mod.mass, mod.stiffness)
        return w[::2][:2] / (2 * np.pi)

    paper = np.array([first_two("paper", m) for m in (4, 8, 16, 32, 48)])
    assert np.all(np.diff(paper, axis=0) < 0), "Rayleigh-Ritz: monotone from above"
    legendre = np.array([first_two("legendre", m) for m in (4, 8, 16, 32)])
    assert np.all(np.diff(legendre, axis=0) < 1e-9)
    np.testing.assert_allclose(legendre[-1], legendre[-2], rtol=3e-4)
    np.testing.assert_allclose(paper[-1], legendre[-1], rtol=1.5e-2)
    assert np.all(paper[-1] > legendre[-1])
