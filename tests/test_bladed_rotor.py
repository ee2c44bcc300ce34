"""The coupled bladed rotor: rigid-blade limit, symmetry, multi-blade coordinates against Floquet."""

from dataclasses import replace

import numpy as np
import pytest

from solvers import modal
from solvers.bases import BladeBasis, ShaftBasis
from solvers.floquet import multipliers
from solvers.state_space import state_matrix
from solvers.system import assemble_bladed_rotor, assemble_shaft_disk, periodic_state_matrix

SPEED = 100 * np.pi


def _bladed(rotor, m=6, n=4, kind="paper", **kw):
    return assemble_bladed_rotor(rotor, ShaftBasis(kind, rotor.shaft.length, m),
                                 BladeBasis("geometric", rotor.blades.length, n), **kw)


@pytest.mark.parametrize("angles", ["frozen", "coleman"])
@pytest.mark.parametrize("speed", [0.0, SPEED])
def test_rigid_blade_limit_is_the_lumped_disk(rotor, angles, speed):
    """Very stiff blades: the system modes of the lumped model of the shaft issue, within 0.1 %."""
    stiff = replace(rotor, blades=replace(rotor.blades, youngs_modulus=rotor.blades.youngs_modulus * 1e6))
    lump = assemble_shaft_disk(stiff, ShaftBasis("paper", rotor.shaft.length, 6))
    ours = modal.modes(_bladed(stiff).linear_model(angles), speed).frequency[:8]
    theirs = modal.modes(lump, speed).frequency[:8]
    np.testing.assert_allclose(ours, theirs, rtol=1e-3)


@pytest.mark.parametrize("count", [3, 28])
@pytest.mark.parametrize("theta", [0.0, 0.37])
def test_rigid_blades_of_their_own_are_the_lumped_disk(rotor, count, theta):
    """Blades with no functions (``model.blades=rigid`` in the transient), each a rigid body summed by the blade
    kinematics at the rotor angle theta, give exactly the matrices of the disk with the blade row lumped into it
    by the closed form (N M_b, J_p = N int rhoA (r+s)^2, J_d = J_p / 2 for N >= 3): the mass, gyroscopic and
    stiffness, frozen at any angle and in multi-blade coordinates, with no spin load of the full set."""
    r = replace(rotor, blades=replace(rotor.blades, count=count))
    basis = ShaftBasis("legendre", r.shaft.length, 6)
    lump = assemble_shaft_disk(r, basis)
    br = assemble_bladed_rotor(r, basis, BladeBasis("geometric", r.blades.length, 0))
    assert br.index.size == lump.size
    scale = np.abs(lump.mass).max()
    for angles in ("frozen", "coleman"):
        own = br.linear_model(angles, theta)
        for name in ("mass", "gyroscopic", "stiffness", "damping", "spin_stiffness"):
            np.testing.assert_allclose(getattr(own, name), getattr(lump, name), rtol=0,
                                       atol=1e-12 * max(np.abs(getattr(lump, name)).max(), scale), err_msg=name)
    assert np.abs(br.parts(theta).spin_load).max() <= 1e-12 * r.blades.count * r.blades.mass * r.blades.tip_radius


def test_a_rotor_without_blades_is_the_shaft_disk_model(rotor):
    """No blade row (``rotor.blades`` None): the bladed rotor has the shaft's coordinates only and is the
    shaft-disk model of the disk alone in both blade-angle treatments (the no-blade path adds nothing), and the
    row's removal removes exactly its lumped mass N M_b W_0(L)^2; the physics of such a rotor is checked against
    the FE model in tests/test_own_rotor.py (bare_overhung_fan)."""
    bare = replace(rotor, blades=None)
    basis = ShaftBasis("legendre", bare.shaft.length, 6)
    br = assemble_bladed_rotor(bare, basis, None)
    lump = assemble_shaft_disk(bare, basis)
    assert br.names == lump.names
    for angles in ("frozen", "coleman"):
        np.testing.assert_array_equal(br.linear_model(angles).mass, lump.mass)
    with_row = assemble_shaft_disk(rotor, basis)
    extra = with_row.mass - lump.mass
    np.testing.assert_allclose(extra[0, 0], rotor.blades.count * rotor.blades.mass * basis.evaluate(
        bare.shaft.length)[0, 0] ** 2, rtol=1e-12)


def test_coordinate_names_follow_the_paper(rotor):
    small = replace(rotor, blades=replace(rotor.blades, count=3))
    names = _bladed(small, m=1, n=2).names
    assert names == ("U_0", "V_0", "U_1", "V_1", "X1_1", "X2_1", "X1_2", "X2_2", "X1_3", "X2_3")


def test_frozen_model_structure_and_conservative_spectrum(undamped_rotor):
    rotor = undamped_rotor
    lm = _bladed(rotor).linear_model("frozen", theta=0.3)
    m, g = lm.mass, lm.gyroscopic
    k = lm.stiffness + SPEED**2 * lm.spin_stiffness
    np.testing.assert_allclose(m, m.T, atol=1e-12 * np.abs(m).max())
    assert np.linalg.eigvalsh(m).min() > 0
    np.testing.assert_allclose(g, -g.T, atol=1e-12 * np.abs(g).max())
    np.testing.assert_allclose(k, k.T, atol=1e-9 * np.abs(k).max())
    lam = modal.modes(lm, SPEED).eigenvalues
    assert np.all(np.abs(lam.real) < 1e-9 * np.abs(lam.imag))


def test_frequencies_do_not_depend_on_the_blade_offset(rotor):
    """Identical blades on an isotropic shaft: rotating the whole blade set changes nothing."""
    br = _bladed(rotor)
    f0 = modal.modes(br.linear_model("frozen", 0.0), SPEED).frequency[:40]
    for theta in (0.1, 0.77, 2.0):
        np.testing.assert_allclose(modal.modes(br.linear_model("frozen", theta), SPEED).frequency[:40], f0,
                                   rtol=1e-9)


def test_multiblade_equations_are_time_invariant(rotor):
    br = _bladed(rotor, m=3, n=2)
    a, b = br.linear_model("coleman", 0.0), br.linear_model("coleman", 0.9)
    for name in ("mass", "gyroscopic", "stiffness", "spin_stiffness", "damping"):
        x, y = getattr(a, name), getattr(b, name)
        np.testing.assert_allclose(x, y, atol=1e-9 * max(np.abs(x).max(), 1.0), err_msg=name)


def test_multiblade_eigenvalues_match_floquet_multipliers(rotor):
    """Exact check of the multi-blade (Coleman) model: the Floquet multipliers of the time-periodic
    fixed-frame equations over one revolution are exp(lambda T) of its eigenvalues."""
    small = replace(rotor, blades=replace(rotor.blades, count=4),
                    shaft=replace(rotor.shaft, internal_damping_ratio=0.01))
    br = _bladed(small, m=2, n=1, kind="legendre")
    period = 2 * np.pi / SPEED
    mu = multipliers(periodic_state_matrix(br, SPEED), period, 2 * br.index.size)
    lm = br.linear_model("coleman")
    m, c, k = lm.matrices(SPEED)

    lam = np.linalg.eigvals(state_matrix(m, c, k))
    expected = np.exp(lam * period)
    for x in mu:
        assert np.min(np.abs(expected - x)) < 1e-6 * max(abs(x), 1.0)
    for x in expected:
        assert np.min(np.abs(mu - x)) < 1e-6 * max(abs(x), 1.0)


def test_first_system_modes_converge_with_shaft_and_blade_modes(rotor):
    def first_two(m, n):
        ms = modal.modes(_bladed(rotor, m=m, n=n, kind="legendre").linear_model("frozen"), 0.0)
        f = np.sort(ms.frequency[ms.shaft_share >= 0.5])
        return f[[0, 2]]

    by_m = np.array([first_two(m, 4) for m in (4, 8, 16)])
    by_n = np.array([first_two(12, n) for n in (2, 4, 8)])
    for seq in (by_m, by_n):
        d = np.abs(np.diff(seq, axis=0))
        assert np.all(d[-1] <= d[0] + 1e-9)
        np.testing.assert_allclose(seq[-1], seq[-2], rtol=2e-3)


@pytest.mark.parametrize("angles, blocks", [("frozen", 27), ("coleman", 15)])
def test_blockwise_eigenproblem_is_the_whole_one(rotor, angles, blocks):
    """The eigenproblem split where the multi-blade transform decouples it (only the 1-ND pair couples
    to the shaft) has the spectrum of one solve of the whole state matrix, and its vectors satisfy
    (lambda^2 M + lambda C + K) f = 0. Blocks for 28 blades: shaft + 1-ND pair, collective, differential
    and each other nodal-diameter column (frozen) or pair (multi-blade, where the pair's columns couple)."""
    lm = _bladed(rotor, n=3).linear_model(angles, theta=0.4)
    m, c, k = lm.matrices(SPEED)
    transformed = [lm.decoupling.T @ a @ lm.decoupling for a in (m, c, k)] if lm.decoupling is not None else [m, c, k]
    assert len(modal.coupled_blocks(*transformed)) == blocks
    lam, vec = modal.eigen_blockwise(m, c, k, lm.decoupling)
    whole = np.linalg.eigvals(state_matrix(m, c, k))
    key = lambda x: (np.round(x.imag, 6), np.round(x.real, 6))  # noqa: E731
    np.testing.assert_allclose(sorted(lam, key=key), sorted(whole, key=key), rtol=1e-8, atol=1e-8)
    for i in range(0, lam.size, 7):
        v = vec[:, i]
        residual = (lam[i] ** 2 * m + lam[i] * c + k) @ v
        assert np.linalg.norm(residual) <= 1e-8 * np.linalg.norm(k) * np.linalg.norm(v)


def test_campbell_branches_keep_their_names_through_zero_frequency(paper_rotor):
    """The paper's model (frozen blade angles, its bearings on the damped supports): the first backward branch
    (14.86 Hz at rest) falls through zero frequency near 2520 rpm and comes out whirling forward. Followed
    by continuity it stays 'backward 1' (no jump), 'forward 1' stays the 34 Hz mode, and the 47 Hz backward
    crossing of 1X is reported for 'backward 2', where the frequency-sorted families had named it mode 1."""
    model = _bladed(paper_rotor).linear_model("frozen")
    speeds = np.linspace(0.0, 3000 * np.pi / 30, 31)
    sets = modal.mode_sets(model, speeds)
    c = modal.campbell(model, speeds, 2, sets=sets)
    bw1 = (c["family"] == "backward") & (c["mode"] == 1)
    fw1 = (c["family"] == "forward") & (c["mode"] == 1)
    signed = np.where(c["whirl"][bw1] >= 0, 1.0, -1.0) * c["frequency"][bw1]
    assert signed[0] == pytest.approx(-14.86, rel=5e-3) and signed[-1] > 0, "backward at rest, forward at speed"
    assert np.abs(np.diff(signed)).max() < 1.5, "continuous in signed frequency"
    assert c["frequency"][fw1].min() == pytest.approx(14.86, rel=5e-3) and c["frequency"][fw1][-1] > 34.0
    crossings = modal.critical_speeds(model, speeds, "backward", 2, sets=sets)
    assert [k for k, _ in crossings] == [1, 2] and crossings[1][1] * 30 / np.pi == pytest.approx(2826, rel=2e-3)


def test_campbell_of_straight_line_modes_on_anisotropic_bearings(rotor):
    """Without cross-coupling, anisotropic bearings give straight-line modes at rest (whirl 0): the
    branches are named by the whirl they take once spinning, and a 4-point grid gives the fine grid's
    critical speeds (the branch is followed inside each bracket)."""
    brs = tuple(replace(b, stiffness=np.diag([4.5e7, b.stiffness[1, 1]])) if b.name == "b2" else
                replace(b, stiffness=np.diag([9e6, b.stiffness[1, 1]])) if b.name == "b3" else b
                for b in rotor.bearings)
    model = assemble_shaft_disk(rotor.with_bearings(brs), ShaftBasis("paper", rotor.shaft.length, 6))
    top = 3000 * np.pi / 30
    fine = np.linspace(0.0, top, 61)
    sets = modal.mode_sets(model, fine)
    c = modal.campbell(model, fine, 2, sets=sets)
    spinning = c["speed"] > 0.3 * top
    assert (np.sign(c["whirl"][spinning]) == np.where(c["family"][spinning] == "forward", 1, -1)).all()
    for fam in ("forward", "backward"):
        ref = modal.critical_speeds(model, fine, fam, 2, sets=sets)
        coarse = modal.critical_speeds(model, np.linspace(0.0, top, 4), fam, 2)
        assert ref, fam
        np.testing.assert_allclose([w for _, w in coarse], [w for _, w in ref], rtol=1e-6)
