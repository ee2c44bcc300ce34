"""Blade-loss transient stage: run-down with tip rub (Sections 4, 7.2, 8.1; Figs. 8-12, 16).

Writes ``timeseries.parquet``, ``events.parquet``, ``summary.parquet``, ``status.json`` and
``transient.rrd`` (time series, disk orbit, 3D replay) into the job directory."""

from __future__ import annotations

import json
import logging
import time

import numpy as np
import pandas as pd
import rerun as rr
import rerun.blueprint as rrb
from tqdm import tqdm

from solvers import geometry, transient
from solvers.blades import blade_forms, critical_tip_loads
from solvers.params import Rotor

from ..build import CM, RPM, Discretisation, blade_basis_for, bladed_rotor, discretisation_from, rotor_from
from ..context import Job
from ..io.atomic import write_text
from ..io.recording import recording, send_series

log = logging.getLogger(__name__)


def transient_inputs(cfg):
    """(rub case, speed profile, blade loss, run options, integrator) of a validated config."""
    r, tc = cfg.rub, cfg.transient
    case = transient.RubCase(
        clearance=float(cfg.clearance) * CM, name=str(r.name), penalty_stiffness=float(tc.penalty_stiffness),
        penalty_damping=float(tc.penalty_damping), penalty_exponent=float(tc.penalty_exponent),
        filler_stiffness=float(r.filler_stiffness), filler_gap=float(r.filler_gap),
        shear_strength=float(r.shear_strength), filler_density=float(r.filler_density),
        friction_static=float(r.friction_static), friction_dynamic=float(r.friction_dynamic),
        friction_velocity=float(tc.friction_velocity), stribeck_velocity=float(tc.stribeck_velocity))
    speed = transient.SpeedProfile(
        kind=tc.speed_profile, deceleration=float(tc.deceleration_rpm_per_s) * RPM,
        time_constant=float(tc.time_constant), table_time=tuple(float(x) for x in tc.table_time),
        table_speed=tuple(float(x) * RPM for x in tc.table_rpm), gas_torque=float(tc.gas_torque),
        drive_torque=float(tc.drive_torque), min_speed=float(tc.min_rpm) * RPM, spin_reaction=bool(tc.spin_reaction))
    loss = transient.BladeLoss(loss_time=float(tc.loss_time), loss_angle=np.radians(float(tc.loss_angle_deg)),
                               remove_blade=bool(tc.remove_blade), residual_unbalance=float(tc.residual_unbalance))
    options = transient.RunOptions(duration=float(tc.duration), decimate=int(tc.decimate),
                                   divergence_limit=float(tc.divergence_limit),
                                   bearing_failure=bool(tc.bearing_failure))
    return case, speed, loss, options, transient.Integrator(method=tc.method, step=float(tc.step))


def simulate(cfg, progress: bool = True):
    """Build the model from a validated config and run it. Returns (result, rotor, disc, br)."""
    rotor, disc = rotor_from(cfg), discretisation_from(cfg)
    br = bladed_rotor(rotor, disc)
    case, speed, loss, opts, integrator = transient_inputs(cfg)
    model = transient.build(br, rotor, case, speed, transient.unbalances_of(loss, rotor))
    ub = rotor.unbalance
    y0 = transient.steady_unbalance_state(br, rotor.speed, loss.residual_unbalance, ub.phase, ub.axial_offset)
    bar = tqdm(total=opts.duration, unit="s sim", desc="transient", disable=not progress,
               bar_format="{l_bar}{bar}| {n:.3f}/{total:.3f} s simulated [{elapsed}<{remaining}]")

    fault = cfg.debug.fault
    fault_here = fault != "none" and (cfg.debug.fault_job is None or cfg.debug.fault_job == _job_number())

    def tick(t: float, total: float) -> None:
        bar.n = min(t, total)
        bar.refresh()
        if fault_here and t >= float(cfg.debug.fault_at) * total:
            inject_fault(fault)

    res = transient.run(model, y0, opts, integrator, progress=tick)
    bar.close()
    return res, rotor, disc, br


def _job_number() -> int | None:
    from hydra.core.hydra_config import HydraConfig

    try:
        return HydraConfig.get().job.get("num")
    except ValueError:
        return None


def inject_fault(kind: str) -> None:
    """Fault injection for the fault-tolerance tests (debug.fault)."""
    import os
    import signal

    if kind == "raise":
        raise RuntimeError("injected fault (debug.fault=raise)")
    os.kill(os.getpid(), signal.SIGTERM if kind == "sigterm" else signal.SIGKILL)
    time.sleep(5)


def timeseries_table(res, rotor) -> tuple[pd.DataFrame, dict[str, str]]:
    c = res.disk_centre()
    n_blades = rotor.blades.count
    data = {
        "time": res.time, "speed_rpm": res.speed() / RPM, "theta": res.angle(),
        "disk_u": c[:, 0], "disk_v": c[:, 1], "disk_radial": np.hypot(c[:, 0], c[:, 1]),
        "total_contact_load": res.tips.force.sum(axis=1),
        "contact_count": (res.tips.force > 0).sum(axis=1).astype(np.int64),
        "friction_torque": res.tips.friction_torque.sum(axis=1), "plough_torque": res.tips.plough_torque.sum(axis=1),
    }
    units = {"time": "s", "speed_rpm": "rpm", "theta": "rad", "disk_u": "m", "disk_v": "m", "disk_radial": "m",
             "total_contact_load": "N", "contact_count": "-", "friction_torque": "N m", "plough_torque": "N m"}
    for j in range(n_blades):
        data[f"tip_load_{j + 1}"] = res.tips.force[:, j]
        units[f"tip_load_{j + 1}"] = "N"
    for j in range(n_blades):
        data[f"tip_deflection_{j + 1}"] = res.tips.deflection[:, j]
        units[f"tip_deflection_{j + 1}"] = "m"
    disp = res.bearing_displacement()
    for i, name in enumerate(res.model.bearing_names):
        data[f"bearing_load_{name}"] = res.bearing_load[:, i]
        units[f"bearing_load_{name}"] = "N"
        for a, axis in enumerate("uv"):
            data[f"bearing_{axis}_{name}"] = disp[:, i, a]
            units[f"bearing_{axis}_{name}"] = "m"
    return pd.DataFrame(data), units


def first_peak(time: np.ndarray, radial: np.ndarray) -> int:
    """Index of the first clear maximum of the disk-centre radius after the loss (the 'free movement'
    right after the blade loss, Fig. 9's first peak): the first local maximum whose prominence is at
    least a tenth of the largest radius; the global maximum if there is none."""
    from scipy.signal import find_peaks

    if radial.size < 3:
        return int(np.argmax(radial))
    peaks, _ = find_peaks(radial, prominence=0.1 * float(radial.max()))
    return int(peaks[0]) if peaks.size else int(np.argmax(radial))


def summary_row(cfg, res, ts: pd.DataFrame, rotor, disc: Discretisation) -> dict:
    """Peaks and the inputs of Figs. 13-15 for one job."""
    i = int(np.argmax(ts.disk_radial.to_numpy()))
    f = ts.total_contact_load.to_numpy()
    k = int(np.argmax(f)) if f.size else 0
    starts = [e["time"] for e in res.events if e["kind"] == "contact_start"]
    first = min(starts) if starts else np.nan
    duration = np.nan
    if starts:
        t = ts.time.to_numpy()
        after = (t >= first) & (f <= 0.0)
        duration = float(t[after][0] - first) if after.any() else float(t[-1] - first)
    forms = blade_forms(rotor.blades, blade_basis_for(disc, rotor))
    p_cr = critical_tip_loads(forms, float(cfg.rotor.speed_rpm) * RPM)[0]
    tip_loads = res.tips.force
    fp = first_peak(ts.time.to_numpy(), ts.disk_radial.to_numpy())
    return {
        "status": res.status, "clearance": float(cfg.clearance) * CM,
        "filler_stiffness": float(cfg.rub.filler_stiffness),
        "rub": str(cfg.rub.name), "time_end": float(ts.time.iloc[-1]),
        "peak_disk_radial": float(ts.disk_radial.iloc[i]), "time_at_peak": float(ts.time.iloc[i]),
        "speed_at_peak_rpm": float(ts.speed_rpm.iloc[i]),
        "first_peak_disk_radial": float(ts.disk_radial.iloc[fp]), "time_at_first_peak": float(ts.time.iloc[fp]),
        "speed_at_first_peak_rpm": float(ts.speed_rpm.iloc[fp]),
        "peak_contact_load": float(f[k]) if f.size else 0.0, "time_at_peak_contact": float(ts.time.iloc[k]),
        "speed_at_peak_contact_rpm": float(ts.speed_rpm.iloc[k]),
        "max_tip_load": float(tip_loads.max()), "first_contact_time": float(first),
        "first_contact_duration": float(duration),
        "blades_beyond_critical_load": int((tip_loads.max(axis=0) > p_cr).sum()),
        "critical_tip_load_rotating": float(p_cr),
        "max_tip_deflection": float(np.abs(res.tips.deflection).max()),
        "bearings_failed": int((~res.bearings_alive).sum()),
        "unbalance_force": float(rotor.unbalance.moment * (float(cfg.rotor.speed_rpm) * RPM) ** 2),
        "tip_radius": float(rotor.blades.tip_radius),
        "max_tip_deflection_ratio": float(np.abs(res.tips.deflection).max() / rotor.blades.length),
        **{f"peak_bearing_load_{n}": float(res.bearing_load[:, j].max())
           for j, n in enumerate(res.model.bearing_names)},
        **{f"peak_bearing_displacement_{n}": float(np.hypot(*res.bearing_displacement()[:, j].T).max())
           for j, n in enumerate(res.model.bearing_names)},
    }


SUMMARY_UNITS = {
    "status": "-", "clearance": "m", "filler_stiffness": "N/m", "rub": "-", "time_end": "s", "peak_disk_radial": "m",
    "time_at_peak": "s", "speed_at_peak_rpm": "rpm", "first_peak_disk_radial": "m", "time_at_first_peak": "s",
    "speed_at_first_peak_rpm": "rpm", "peak_contact_load": "N", "time_at_peak_contact": "s",
    "speed_at_peak_contact_rpm": "rpm", "max_tip_load": "N", "first_contact_time": "s",
    "first_contact_duration": "s", "blades_beyond_critical_load": "-", "critical_tip_load_rotating": "N",
    "max_tip_deflection": "m", "max_tip_deflection_ratio": "-", "bearings_failed": "-", "unbalance_force": "N",
    "tip_radius": "m",
}


#: lateral tip deflection / blade length beyond which the linear blade (second-order shortening) is
#: outside its range: the shortening 1/2 int eta'^2 is then off by more than a few per cent
LINEAR_BLADE_LIMIT = 0.2


def blueprint() -> rrb.Blueprint:
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.TimeSeriesView(origin="/series/disk", name="Disk centre [m]"),
                rrb.TimeSeriesView(origin="/series/contact", name="Contact load [N]"),
                rrb.TimeSeriesView(origin="/series/speed", name="Speed [rpm]"),
                rrb.TimeSeriesView(origin="/series/bearings/loads", name="Bearing loads [N]"),
                rrb.TimeSeriesView(origin="/series/bearings/displacement", name="Bearing displacement [m] (Fig. 8)"),
            ),
            rrb.Vertical(
                rrb.Spatial3DView(origin="/replay", name="3D replay"),
                rrb.Spatial2DView(origin="/orbit", name="Disk orbit (Fig. 12)"),
                row_shares=[2, 1],
            ),
            column_shares=[1, 1],
        ),
        collapse_panels=True,
    )


def _load_colours(loads: np.ndarray, scale: float) -> np.ndarray:
    """Blue (no load) to red (scale and above)."""
    x = np.clip(loads / max(scale, 1e-9), 0.0, 1.0)
    return np.stack([55 + 200 * x, 90 * (1 - x) + 40, 255 * (1 - x), np.full_like(x, 255)], axis=-1).astype(np.uint8)


def record(job: Job, res, ts: pd.DataFrame, rotor, disc: Discretisation) -> None:
    path = job.out_dir / "transient.rrd"
    t = ts.time.to_numpy()
    with recording(path, "tiprub", job.recording_id, blueprint(), job.meta) as rec:
        send_series(rec, "series/disk/radial", "time", t, ts.disk_radial.to_numpy())
        send_series(rec, "series/disk/u", "time", t, ts.disk_u.to_numpy())
        send_series(rec, "series/disk/v", "time", t, ts.disk_v.to_numpy())
        send_series(rec, "series/contact/total", "time", t, ts.total_contact_load.to_numpy())
        send_series(rec, "series/contact/tip_loads", "time", t, res.tips.force)
        send_series(rec, "series/speed/rpm", "time", t, ts.speed_rpm.to_numpy())
        send_series(rec, "series/bearings/loads", "time", t, res.bearing_load)
        for name in res.model.bearing_names:
            send_series(rec, f"series/bearings/displacement/{name}_v", "time", t, ts[f"bearing_v_{name}"].to_numpy())
        c = res.disk_centre()
        rec.log("orbit/path", rr.LineStrips2D([c * 100.0 / rotor.blades.tip_radius]), static=True)
        clr = float(job.cfg.clearance) * CM
        ring = np.linspace(0, 2 * np.pi, 181)
        rec.log("orbit/clearance", rr.LineStrips2D([np.column_stack([np.cos(ring), np.sin(ring)]) * clr * 100
                                                     / rotor.blades.tip_radius], colors=[[200, 60, 60]]), static=True)
        case_r = rotor.blades.tip_radius + clr
        rec.log("replay/case", rr.LineStrips3D([np.column_stack([case_r * np.cos(ring), case_r * np.sin(ring),
                                                                np.full(ring.size, rotor.shaft.length)])],
                                               colors=[[150, 150, 150]]), static=True)
        frames = np.unique(np.linspace(0, len(t) - 1, int(job.cfg.transient.replay_frames)).astype(int))
        bb = blade_basis_for(disc, rotor)
        ns, nb, count = res.model.ns, res.model.modes, res.model.count
        z = np.linspace(0.0, rotor.shaft.length, 40)
        shaft_basis = disc.shaft_basis_for(rotor.shaft.length)
        load_scale = max(float(res.tips.force.max()), 1.0)
        for fi in frames:
            rec.set_time("time", duration=float(t[fi]))
            f = res.state[fi, :ns]
            x = res.state[fi, ns:ns + count * nb].reshape(count, nb)
            cen, sl = geometry.disk_state(shaft_basis, f)
            rec.log("replay/shaft", rr.LineStrips3D([geometry.shaft_line(shaft_basis, f, z)], colors=[[30, 144, 255]]))
            rec.log("replay/disk", rr.LineStrips3D([geometry.disk_rim(rotor, cen, sl)], colors=[[200, 200, 50]]))
            lines = geometry.blade_lines(rotor, bb, cen, sl, x, float(res.state[fi, -2]))
            rec.log("replay/blades", rr.LineStrips3D(list(lines), colors=_load_colours(res.tips.force[fi], load_scale)))
            rec.log("orbit/disk", rr.Points2D([c[fi] * 100.0 / rotor.blades.tip_radius], radii=0.05))
    job.written.append(path)


EVENT_UNITS = {"time": "s", "kind": "-", "index": "-", "name": "-", "value": "-", "unit": "-"}


def events_table(res, ts: pd.DataFrame) -> pd.DataFrame:
    rows = []
    for e in res.events:
        kind = e["kind"]
        name = (f"blade {e['index'] + 1}" if kind.startswith("contact") else
                res.model.bearing_names[e["index"]] if kind == "bearing_failure" else "disk")
        unit = "N" if kind != "diverged" else "m"
        rows.append({"time": e["time"], "kind": kind, "index": e["index"], "name": name, "value": e["value"],
                     "unit": unit})
    for col, kind, unit in (("disk_radial", "peak_disk_radial", "m"), ("total_contact_load", "peak_contact_load", "N")):
        i = int(np.argmax(ts[col].to_numpy()))
        rows.append({"time": float(ts.time.iloc[i]), "kind": kind, "index": -1, "name": "disk",
                     "value": float(ts[col].iloc[i]), "unit": unit})
    return pd.DataFrame(rows, columns=list(EVENT_UNITS))


def write_outputs(job: Job, res, rotor: Rotor, disc: Discretisation) -> dict:
    """The stage's tables and recording for a result (complete, diverged, or the part a failed run
    had computed); returns the summary row."""
    ts, units = timeseries_table(res, rotor)
    job.table("timeseries", ts, units, "Blade-loss transient: disk centre, speed, per-blade tip load and lateral "
              "tip deflection, bearing loads, contact count and torques, every transient.decimate steps.")
    job.table("events", events_table(res, ts), EVENT_UNITS,
              "Events of the transient: contact start/end per blade, bearing failures, divergence, peaks. index: "
              "0-based blade (or bearing) index, -1 for the disk; name: the blade numbered from 1 (blade 1 = index "
              "0), the bearing's name, or disk.")
    summary = summary_row(job.cfg, res, ts, rotor, disc)
    job.table("summary", pd.DataFrame([summary]),
              {**SUMMARY_UNITS, **{k: "N" for k in summary if k.startswith("peak_bearing_load")},
               **{k: "m" for k in summary if k.startswith("peak_bearing_displacement")}},
              "Summary of the transient (one row): peaks, first contact and the inputs of Figs. 13-15.")
    record(job, res, ts, rotor, disc)
    return summary


def run(job: Job) -> None:
    """The blade-loss transient stage. A run stopped by an exception (SIGTERM, a fault) still writes
    the samples it had and a status 'failed' with the simulated time reached, then re-raises."""
    cfg = job.cfg
    t0 = time.perf_counter()
    status = {"status": "failed", "reason": "", "simulated_time": 0.0}
    try:
        try:
            res, rotor, disc, _ = simulate(cfg, progress=True)
        except transient.TransientFailed as err:
            part = err.result
            status.update(reason=part.reason, simulated_time=round(float(part.time[-1]), 12), steps=int(part.steps))
            if part.time.size > 1:
                write_outputs(job, part, rotor_from(cfg), discretisation_from(cfg))
            raise
        elapsed = time.perf_counter() - t0
        summary = write_outputs(job, res, rotor, disc)
        status = {"status": res.status, "reason": res.reason, "simulated_time": round(float(res.time[-1]), 12),
                  "steps": int(res.steps), "wall_time": elapsed}
        log.info("transient: %s, %.3f s simulated in %.2f s, peak disk radial %.4f m, peak contact %.3f MN",
                 res.status, res.time[-1], elapsed, summary["peak_disk_radial"], summary["peak_contact_load"] / 1e6)
        if summary["max_tip_deflection_ratio"] > LINEAR_BLADE_LIMIT:
            status["warnings"] = [f"blade tip deflection {summary['max_tip_deflection_ratio']:.2f} L is beyond the "
                                  f"range of the linear blade with second-order shortening ({LINEAR_BLADE_LIMIT} L)"]
            log.warning(status["warnings"][0])
    except Exception as err:  # a failed job writes what it has and a status, then the sweep goes on
        status["reason"] = status["reason"] or f"{type(err).__name__}: {err}"
        log.exception("transient failed")
        raise
    finally:
        write_text(job.out_dir / "status.json", json.dumps(status, indent=2))
