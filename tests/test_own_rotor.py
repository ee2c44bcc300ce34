"""Your own rotor (issue 18): the Galerkin model of both shipped rotors against an independent finite-element
model written for the tests (``tests/fe_rotor.py``: Hermite-cubic Rayleigh beam elements from the textbook
matrices), which is itself checked against closed forms first.

Both rotors with their blades rigid (lumped into the bladed disk, as the FE model lumps them): the paper's
(``sinha_fan``: a uniform shaft, guided root on bearing b1, the overhung disk) on its default Legendre basis
(m = 12), and ``overhung_fan`` (three stepped sections, a free root, two bearings, two disks inside the span
and the fan overhung) on its spline basis (m = 32) reduced to its modes below 3 kHz with the static shapes
at the bearings and the disk (``solvers.reduction``: 14 functions a plane). The FE model has 60 elements
(converged: 120 elements give the same frequencies to 1e-6)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

from pipeline.build import discretisation_from, linear_model, rotor_from
from solvers import modal
from tests import fe_rotor as fe
from tests.conftest import compose_config

ROTORS = ("sinha_fan", "overhung_fan")
#: the rotors the FE model checks: the shipped ones with their blades rigid, and overhung_fan without its blade
#: row (its fan disk alone: a rotor with no blades)
CHECKED = {"sinha_fan": ["rotor=sinha_fan"], "overhung_fan": ["rotor=overhung_fan"],
           "bare_overhung_fan": ["rotor=overhung_fan", "rotor.blades=null"]}
#: the acceptance of issue 18 [-]
TOLERANCE = 5e-3
RPM = np.pi / 30.0
#: the FE model's elements (converged: ``test_fe_reference_is_converged``)
ELEMENTS = 60


def _forward(fe_model: fe.FeRotor, vec: np.ndarray, z: float) -> np.ndarray:
    """Whether each mode whirls forward at z: its forward circle larger than its backward one."""
    uv = fe_model.station(z) @ vec
    return abs(uv[0] + 1j * uv[1]) > abs(uv[0] - 1j * uv[1])


@pytest.fixture(scope="module", params=list(CHECKED))
def shipped(request):
    """(name, rotor, the Galerkin model with rigid blades, the FE model, the top speed [rad/s])."""
    cfg = compose_config([*CHECKED[request.param], "model.blades=rigid"])
    rotor = rotor_from(cfg)
    return (request.param, rotor, linear_model(rotor, discretisation_from(cfg)), fe.of_rotor(rotor, ELEMENTS),
            float(cfg.modal.campbell_max_rpm) * RPM)


# ---------------------------------------------------------------------------------------------------------
# the FE reference itself
# ---------------------------------------------------------------------------------------------------------

def test_fe_reference_matches_the_euler_bernoulli_beam():
    """Free-free and clamped-free slender beams: (beta_n L)^2 sqrt(EI / rho A) / L^2 with beta_n L = 4.730,
    7.853, 10.996 (free-free) and 1.875, 4.694, 7.855 (cantilever); the rotary inertia of a 1 mm rod moves
    them by less than 1e-5 (of a 5 mm rod by up to 1.5e-4, which the test sees)."""
    sec = fe.Section(0.0, 2.0, 0.001, 0.0, 7800.0, 2.0e11)
    scale = np.sqrt(sec.youngs_modulus * sec.second_moment / (sec.density * sec.area)) / 2.0**2
    for root, roots in (("free", [4.7300408, 7.8532046, 10.9956078]), ("clamped", [1.8751041, 4.6940911, 7.8547574])):
        lam, _ = fe.eigenvalues(fe.assemble([sec], [], [], root, 80), 0.0)
        w = np.unique(np.round(lam.imag[lam.imag > 1.0], 6))[:3]
        np.testing.assert_allclose(w, np.array(roots) ** 2 * scale, rtol=2e-5)


def test_fe_reference_forward_whirl_of_an_overhung_disk_rises_with_speed():
    """A disk with polar inertia at the tip of a cantilever: the gyroscopic moment stiffens forward whirl and
    softens backward whirl, and the two split symmetrically in the limit of small speed."""
    sec = fe.Section(0.0, 1.0, 0.02, 0.0, 7800.0, 2.0e11)
    model = fe.assemble([sec], [fe.Disk(1.0, 20.0, 0.5, 1.0)], [], "clamped", 40)
    lam0, _ = fe.eigenvalues(model, 0.0)
    lam, vec = fe.eigenvalues(model, 200.0)
    fwd = _forward(model, vec, 1.0)
    w0 = lam0.imag[0]
    assert lam.imag[fwd][0] > w0 > lam.imag[~fwd][0]


def test_fe_reference_is_converged(shipped):
    """60 and 120 elements give the same whirl frequencies at the top speed to 1e-6."""
    _, rotor, _, coarse, top = shipped
    fine = fe.of_rotor(rotor, 2 * ELEMENTS)
    np.testing.assert_allclose(fe.eigenvalues(coarse, top)[0].imag[:8], fe.eigenvalues(fine, top)[0].imag[:8],
                               rtol=1e-6)


# ---------------------------------------------------------------------------------------------------------
# the Galerkin model against it
# ---------------------------------------------------------------------------------------------------------

def test_whirl_frequencies_match_the_fe_model(shipped):
    """The first four whirl modes: at rest (each a pair) and at the top of the Campbell diagram, forward and
    backward apart (the whirl at the bladed disk; the gyroscopic moments split them), within 0.5 % of the FE
    model."""
    name, rotor, model, fe_model, top = shipped
    rest = modal.modes(model, 0.0, min_shaft_share=0.0).frequency[:8]
    np.testing.assert_allclose(rest, fe.eigenvalues(fe_model, 0.0)[0].imag[:8] / (2 * np.pi), rtol=TOLERANCE,
                               err_msg=f"{name} at rest")
    ms = modal.modes(model, top, min_shaft_share=0.0)
    lam, vec = fe.eigenvalues(fe_model, top)
    fe_forward = _forward(fe_model, vec, rotor.disk_position)
    for family, ours, ref in (("forward", ms.frequency[ms.whirl > 0], lam.imag[fe_forward]),
                              ("backward", ms.frequency[ms.whirl < 0], lam.imag[~fe_forward])):
        np.testing.assert_allclose(ours[:4], ref[:4] / (2 * np.pi), rtol=TOLERANCE, err_msg=f"{name} {family}")


def _fe_critical_speeds(fe_model: fe.FeRotor, z: float, top: float, count: int = 2) -> list[float]:
    """Speeds [rad/s] where the k-th forward whirl frequency of the FE model equals the spin (k = 1..count):
    bracketed on a grid of speeds, each located by Brent's method."""
    def forward_frequencies(w: float) -> np.ndarray:
        lam, vec = fe.eigenvalues(fe_model, w)
        return lam.imag[_forward(fe_model, vec, z)][:count]

    grid = np.linspace(1.0, top, 9)
    gaps = np.array([forward_frequencies(w) for w in grid]) - grid[:, None]
    out = []
    for k in range(count):
        i = np.flatnonzero(gaps[:-1, k] * gaps[1:, k] < 0)
        if i.size:
            out.append(brentq(lambda w, k=k: forward_frequencies(w)[k] - w, grid[i[0]], grid[i[0] + 1], rtol=1e-7))
    return out


def test_critical_speeds_match_the_fe_model(shipped):
    """The first two forward 1X critical speeds (up to four times the operating speed), within 0.5 % of the FE
    model's."""
    name, rotor, model, fe_model, _ = shipped
    top = 4.0 * rotor.speed
    ours = [w for _, w in modal.critical_speeds(model, np.linspace(0.0, top, 17), family="forward", count=2)]
    ref = _fe_critical_speeds(fe_model, rotor.disk_position, top)
    assert len(ref) == 2 and len(ours) == 2, (name, ours, ref)
    np.testing.assert_allclose(sorted(ours), ref, rtol=TOLERANCE, err_msg=name)


def _peak(amplitude, lo: float, hi: float) -> tuple[float, float]:
    """(speed [rad/s], amplitude [m]) of the largest amplitude on [lo, hi], bracketed on a grid and refined."""
    grid = np.linspace(lo, hi, 200)
    i = int(np.argmax([amplitude(w) for w in grid]))
    res = minimize_scalar(lambda w: -amplitude(w), bounds=(grid[max(i - 1, 0)], grid[min(i + 1, 199)]),
                          method="bounded", options={"xatol": 1e-6})
    return float(res.x), -float(res.fun)


def test_unbalance_response_peak_matches_the_fe_model(shipped):
    """The bladed disk's orbit (major semi-axis) under the rotor's unbalance, at its largest over the Campbell
    range, within 0.5 % of the FE model's in amplitude and in speed."""
    name, rotor, model, fe_model, top = shipped
    ub, z = rotor.unbalance, rotor.disk_position

    def ours(w: float) -> float:
        f = modal.unbalance_response(model, np.array([w]), ub.moment, 0.0, ub.axial_offset)[0]
        return fe.orbit_major_axis(model.station(z) @ f)

    def ref(w: float) -> float:
        load = fe_model.station(z, ub.axial_offset)
        dyn = fe_model.stiffness - w**2 * fe_model.mass + 1j * w * (fe_model.damping + w * fe_model.gyroscopic)
        x = np.linalg.solve(dyn, ub.moment * w**2 * (load[0] - 1j * load[1]))
        return fe.orbit_major_axis(fe_model.station(z) @ x)

    w_ours, a_ours = _peak(ours, 0.05 * top, top)
    w_ref, a_ref = _peak(ref, 0.05 * top, top)
    assert a_ours == pytest.approx(a_ref, rel=TOLERANCE), (name, a_ours, a_ref)
    assert w_ours == pytest.approx(w_ref, rel=TOLERANCE), (name, w_ours, w_ref)


@pytest.mark.parametrize("name", ROTORS)
def test_spline_basis_converges_to_the_fe_model(name):
    """The spline basis holds the exact shapes' jumps (of W'' at the steps and disks, of W''' at the bearings):
    at m = 32 its whirl frequencies at the top speed agree with the FE model's to 1e-6 on both rotors (a knot
    only C2 at the disks leaves 2e-3 on overhung_fan; the Legendre basis at m = 32 1e-2)."""
    cfg = compose_config([f"rotor={name}", "model.blades=rigid", "model.shaft_basis=spline", "model.shaft_modes=32",
                          "model.shaft_cutoff_hz=null"])
    rotor = rotor_from(cfg)
    top = float(cfg.modal.campbell_max_rpm) * RPM
    ours = modal.modes(linear_model(rotor, discretisation_from(cfg)), top, min_shaft_share=0.0).frequency[:8]
    ref = fe.eigenvalues(fe.of_rotor(rotor, ELEMENTS), top)[0].imag[:8] / (2 * np.pi)
    np.testing.assert_allclose(ours, ref, rtol=1e-6)


# ---------------------------------------------------------------------------------------------------------
# a plain unbalance run-down (rub=none, transient.blade_loss=false) against the FE model in time
# ---------------------------------------------------------------------------------------------------------

#: each rotor run down from its operating speed through its first forward critical with its own unbalance, no
#: case and no blade loss, the spin prescribed, the blades rigid (``model.blades=rigid``: each blade a rigid
#: body of its own in the transient, as the FE model lumps them): sinha_fan from 3000 rpm at 1000 rpm/s (its
#: critical about 2300 rpm), overhung_fan from 5000 rpm at 2000 rpm/s (about 2800 rpm; 0.05 kg m, a residual
#: unbalance: its full blade's 1.65 kg m carries the disk past a third of R), and without its blade row (about
#: 3750 rpm)
RUN_DOWN = ["stage=transient", "rub=none", "transient.blade_loss=false", "speed=constant_deceleration",
            "speed.spin_reaction=false", "model.blades=rigid"]
OVERHUNG_RUN_DOWN = ["transient.duration=1.3", "speed.deceleration=2000", "rotor.unbalance.moment=0.05"]
RUN_DOWNS = {"sinha_fan": ["transient.duration=1.2"], "overhung_fan": OVERHUNG_RUN_DOWN,
             "bare_overhung_fan": OVERHUNG_RUN_DOWN}


def _fe_run_down(rotor, deceleration: float, duration: float) -> tuple[float, float]:
    """(peak disk-centre radius [m], its time [s]) of the FE model run down at ``deceleration`` [rad/s^2] from
    the rotor's speed, from its steady unbalance response there: the FE model reduced to its undamped modes
    at rest below 2 kHz (damping and gyroscopic terms projected whole) and integrated by scipy's DOP853
    (rtol 1e-9), the disk read every 10 us of the dense output."""
    from scipy.integrate import solve_ivp
    from scipy.linalg import eigh

    f = fe.of_rotor(rotor, ELEMENTS)
    w0, ub, z = rotor.speed, rotor.unbalance, rotor.disk_position
    lam, phi = eigh(f.stiffness, f.mass)
    p = phi[:, np.sqrt(np.clip(lam, 0.0, None)) < 2 * np.pi * 2000.0]
    m, c, g, k = (p.T @ x @ p for x in (f.mass, f.damping, f.gyroscopic, f.stiffness))
    minv, load, r = np.linalg.inv(m), f.station(z, ub.axial_offset) @ p, m.shape[0]

    def rhs(t, y):
        w, th = w0 - deceleration * t, w0 * t - 0.5 * deceleration * t * t
        fx = ub.moment * (w * w * np.cos(th) - deceleration * np.sin(th))
        fy = ub.moment * (w * w * np.sin(th) + deceleration * np.cos(th))
        q, qd = y[:r], y[r:]
        return np.concatenate([qd, minv @ (load[0] * fx + load[1] * fy - c @ qd - w * (g @ qd) - k @ q)])

    at_disk = f.station(z, ub.axial_offset)
    dyn = f.stiffness - w0**2 * f.mass + 1j * w0 * (f.damping + w0 * f.gyroscopic)
    steady = np.linalg.solve(dyn, ub.moment * w0**2 * (at_disk[0] - 1j * at_disk[1]))
    q0 = np.linalg.lstsq(p, steady, rcond=None)[0]
    sol = solve_ivp(rhs, (0.0, duration), np.concatenate([q0.real, (1j * w0 * q0).real]), method="DOP853",
                    rtol=1e-9, atol=1e-12, dense_output=True)
    t = np.linspace(0.0, duration, int(duration / 1e-5) + 1)
    uv = f.station(z) @ p @ sol.sol(t)[:r]
    radius = np.hypot(uv[0], uv[1])
    return float(radius.max()), float(t[np.argmax(radius)])


@pytest.mark.parametrize("name", list(CHECKED))
def test_unbalance_run_down_matches_the_fe_model_in_time(name):
    """The transient kernel's run-down (error-controlled, its peak from every step) against the FE model's: the
    peak disk-centre radius within 3 % and its time within 1 % (measured: sinha_fan -0.27 % and -0.24 %,
    overhung_fan -1.1 % and -0.08 %; on sinha_fan, flipping the reference's gyroscopic sign moves its peak by
    52 %)."""
    from pipeline.build import transient_setup_from
    from solvers import transient

    cfg = compose_config([*CHECKED[name], *RUN_DOWN, *RUN_DOWNS[name]])
    setup = transient_setup_from(cfg)
    res = transient.run(setup.model, setup.initial_state(), setup.options, setup.integrator)
    assert res.status == "ok"
    peak, at = _fe_run_down(setup.rotor, float(cfg.speed.deceleration) * RPM, setup.options.duration)
    assert float(res.peaks.disk_radius[0]) == pytest.approx(peak, rel=0.03)
    assert float(res.peaks.disk_time[0]) == pytest.approx(at, rel=0.01)


def _static_loads(model, fe_model: fe.FeRotor, rotor) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """(name, the Galerkin model's generalized load, the FE model's) of a unit x force at the bladed disk, a
    unit moment there and a unit x force at each bearing."""
    def fe_slope(z: float) -> np.ndarray:
        return fe_model.station(z, 1.0)[0] - fe_model.station(z)[0]

    z = rotor.disk_position
    out = [("disk force", model.station(z)[0], fe_model.station(z)[0]),
           ("disk moment", model.slope(z)[0], fe_slope(z))]
    return out + [(f"{b.name} force", model.station(b.position)[0], fe_model.station(b.position)[0])
                  for b in rotor.bearings]


def test_static_compliance_matches_the_fe_model(shipped):
    """At rest, a unit force and a unit moment at the bladed disk and a unit force at each bearing: the
    deflections at the disk and at every bearing within 0.5 % of the largest of each load against the FE model,
    whose Hermite elements are exact at their nodes for the statics of a beam loaded there: within 1e-6 on the
    reduced bases, which hold these shapes (measured 6e-11, 6e-9 without the blade row; 4.4e-3 when the
    reduction dropped them), and 0.5 % on the paper rotor's Legendre basis, m = 12 (measured 0.14 %)."""
    name, rotor, model, fe_model, _ = shipped
    tolerance = TOLERANCE if name == "sinha_fan" else 1e-6
    stations = [rotor.disk_position] + [b.position for b in rotor.bearings]
    k = model.matrices(0.0)[2]
    for what, load, fe_load in _static_loads(model, fe_model, rotor):
        ours = np.array([model.station(z)[0] @ np.linalg.solve(k, load) for z in stations])
        ref = np.array([fe_model.station(z)[0] @ np.linalg.solve(fe_model.stiffness, fe_load) for z in stations])
        np.testing.assert_allclose(ours, ref, rtol=0.0, atol=tolerance * np.abs(ref).max(), err_msg=f"{name}: {what}")


@pytest.mark.parametrize("blades", ["rigid", "none"])
def test_a_force_at_a_bearing_of_a_rotor_on_two_bearings_moves_it_by_one_over_k(blades):
    """overhung_fan (a free shaft on two bearings: statically determinate) with its default reduced basis: a unit
    force at one bearing is carried by that bearing alone, so it moves by exactly 1 / k_xx and the other bearing
    not at all (the shaft turns about it unbent); to 1e-8."""
    extra = ["model.blades=rigid"] if blades == "rigid" else ["rotor.blades=null"]
    cfg = compose_config(["rotor=overhung_fan", *extra])
    rotor = rotor_from(cfg)
    model = linear_model(rotor, discretisation_from(cfg))
    k = model.matrices(0.0)[2]
    for b in rotor.bearings:
        x = np.linalg.solve(k, model.station(b.position)[0])
        moved = {o.name: float(model.station(o.position)[0] @ x) for o in rotor.bearings}
        k_xx = float(cfg.bearing[b.name].kxx)
        assert moved[b.name] == pytest.approx(1.0 / k_xx, rel=1e-8), b.name
        assert all(abs(v) < 1e-8 / k_xx for name, v in moved.items() if name != b.name), moved


def test_the_reduced_basis_keeps_the_low_modes_and_drops_the_stiff_ones():
    """overhung_fan's spline basis (m = 32) reduced to its modes below 3 kHz and the static shapes: the first
    eight whirl frequencies at the top speed within 1e-4 of the FE model, where the spline basis alone has
    modes up to 190 kHz and the reduced one none beyond four times its cut-off (9.6 kHz: the static shapes'
    Ritz modes; the blades' tenth mode, 30 kHz, sets the transient's step)."""
    cfg = compose_config(["rotor=overhung_fan", "model.blades=rigid"])
    rotor, disc = rotor_from(cfg), discretisation_from(cfg)
    top = float(cfg.modal.campbell_max_rpm) * RPM
    reduced = modal.modes(linear_model(rotor, disc), top, min_shaft_share=0.0).frequency
    full = modal.modes(linear_model(rotor, replace(disc, shaft_cutoff_hz=None)), top, min_shaft_share=0.0).frequency
    ref = fe.eigenvalues(fe.of_rotor(rotor, ELEMENTS), top)[0].imag[:8] / (2 * np.pi)
    np.testing.assert_allclose(reduced[:8], ref, rtol=1e-4)
    assert full.max() > 1e5 and reduced.max() < 4.0 * disc.shaft_cutoff_hz


def test_the_reduced_basis_gives_the_blade_loss_transient_of_the_full_one():
    """overhung_fan's first 0.03 s after a blade loss at 5 cm (the first contacts): its reduced shaft basis (11
    functions a plane, steps of 13 us) gives the peak contact load and disk movement of the unreduced spline
    basis (34 functions, steps of 2 us) within 1 % (measured +0.13 % and 0.00 %; cut at 150 Hz instead of
    3 kHz the peak load is 35 % off)."""
    from pipeline.build import transient_setup_from
    from solvers import transient

    peaks = []
    for cutoff in ("3000", "null"):
        setup = transient_setup_from(compose_config(["rotor=overhung_fan", "stage=transient", "transient.duration=0.03",
                                                     f"model.shaft_cutoff_hz={cutoff}"]))
        res = transient.run(setup.model, setup.initial_state(), setup.options, setup.integrator)
        peaks.append((float(res.peaks.contact_load[0]), float(res.peaks.disk_radius[0]), res.step.step))
    (load, disk, step), (load_full, disk_full, step_full) = peaks
    assert step > 4 * step_full
    assert load == pytest.approx(load_full, rel=0.01)
    assert disk == pytest.approx(disk_full, rel=0.01)
