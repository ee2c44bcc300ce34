"""transient.rrd: the time series, the disk orbit (Fig. 12) and a 3D replay of the run (shaft line,
disk, the blades coloured by tip load, the case)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd
import rerun as rr
import rerun.blueprint as rrb

from solvers import geometry
from solvers.params import Rotor
from solvers.transient import TransientResult

from ..build import Discretisation, blade_basis_for, rigid_blade_basis
from ..context import Job
from ..io.recording import recording, send_series
from ..settings import TransientDisplay

if TYPE_CHECKING:
    from ..stages.transient import Simulation


def blueprint(magnification: float) -> rrb.Blueprint:
    """Series on the left (disk, contact, tip load per blade, speed, bearings), the events' log under
    them; the 3D replay with the shaft's displacement magnified, at true scale, and the orbit on the
    right."""
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.TimeSeriesView(origin="/series/disk", name="Disk centre [m]"),
                rrb.TimeSeriesView(origin="/series/contact", name="Contact load, total [N]"),
                rrb.TimeSeriesView(origin="/series/blades", name="Tip load per blade [N]"),
                rrb.TimeSeriesView(origin="/series/speed", name="Speed [rpm]"),
                rrb.TimeSeriesView(origin="/series/bearings/loads", name="Bearing loads [N]"),
                rrb.TimeSeriesView(origin="/series/bearings/displacement", name="Bearing displacement [m] (Fig. 8)"),
                rrb.TextLogView(origin="/events", name="Events"),
            ),
            rrb.Vertical(
                rrb.Spatial3DView(origin="/replay", name=f"3D replay, shaft and disk displacement x{magnification:g}"),
                rrb.Horizontal(
                    rrb.Spatial3DView(origin="/replay_true_scale", name="3D replay, true scale"),
                    rrb.Spatial2DView(origin="/orbit", name="Disk orbit [% of R] (Fig. 12)"),
                ),
                row_shares=[2, 1],
            ),
            column_shares=[1, 1],
        ),
        collapse_panels=True,
    )


def load_colours(loads: np.ndarray, scale: float) -> np.ndarray:
    """RGBA per blade: blue (no load) to red (``scale`` [N] and above)."""
    x = np.clip(loads / max(scale, 1e-9), 0.0, 1.0)
    return np.stack([55 + 200 * x, 90 * (1 - x) + 40, 255 * (1 - x), np.full_like(x, 255)], axis=-1).astype(np.uint8)


def log_series(rec: rr.RecordingStream, res: TransientResult, ts: pd.DataFrame) -> None:
    """The disk, contact, speed and bearing series on the 'time' timeline."""
    t = ts.time.to_numpy()
    send_series(rec, "series/disk/radial", "time", t, ts.disk_radial.to_numpy())
    send_series(rec, "series/disk/u", "time", t, ts.disk_u.to_numpy())
    send_series(rec, "series/disk/v", "time", t, ts.disk_v.to_numpy())
    send_series(rec, "series/contact/total", "time", t, ts.total_contact_load.to_numpy())
    for j in range(res.tips.force.shape[1]):  # blade 1 is index 0, as in the events table
        send_series(rec, f"series/blades/{j + 1:02d}/tip_load", "time", t, res.tips.force[:, j])
    send_series(rec, "series/speed/rpm", "time", t, ts.speed_rpm.to_numpy())
    send_series(rec, "series/bearings/loads", "time", t, res.bearing_load)
    for name in res.model.bearing_names:
        send_series(rec, f"series/bearings/displacement/{name}_v", "time", t, ts[f"bearing_v_{name}"].to_numpy())


def log_orbit_and_case(rec: rr.RecordingStream, res: TransientResult, rotor: Rotor, clearance: float) -> None:
    """The disk-centre orbit in per cent of R with the clearance circle, and the case [m] in 3D."""
    c = res.disk_centre()
    rec.log("orbit/path", rr.LineStrips2D([c * 100.0 / rotor.outer_radius]), static=True)
    ring = np.linspace(0, 2 * np.pi, 181)
    rec.log("orbit/clearance", rr.LineStrips2D([np.column_stack([np.cos(ring), np.sin(ring)]) * clearance * 100
                                                 / rotor.outer_radius], colors=[[200, 60, 60]]), static=True)
    case_r = rotor.outer_radius + clearance
    case = rr.LineStrips3D([np.column_stack([case_r * np.cos(ring), case_r * np.sin(ring),
                                             np.full(ring.size, rotor.disk_position)])], colors=[[150, 150, 150]])
    for origin in ("replay", "replay_true_scale"):
        rec.log(f"{origin}/case", case, static=True)


@dataclass(frozen=True)
class ReplayFrames:
    """The 3D replay's geometry at its frames [m]: shaft lines (F, 40, 3), disk rims (F, 49, 3), blade
    lines (F, N, k, 3) with their colours (F, N, 4), the orbit's points [% of R] (F, 2), at ``time`` (F,) [s]."""

    time: np.ndarray
    shaft: np.ndarray
    disk: np.ndarray
    blades: np.ndarray
    colours: np.ndarray
    orbit: np.ndarray


def replay_frames(res: TransientResult, rotor: Rotor, disc: Discretisation, frames: int,
                  scale: float) -> ReplayFrames:
    """``frames`` frames of the run with the shaft's and disk's displacements times ``scale`` and the
    blades' own deflections at true scale (they are large already)."""
    t = res.time
    picks = np.unique(np.linspace(0, len(t) - 1, frames).astype(int))
    ns, nb, count = res.model.ns, res.model.modes, res.model.count
    bb = None if count == 0 else geometry.CachedBasis(blade_basis_for(disc, rotor) if nb else rigid_blade_basis(rotor))
    z = np.linspace(0.0, rotor.shaft.length, 40)
    shaft_basis = geometry.CachedBasis(disc.shaft_basis_for(rotor))  # the same points in every frame
    load_scale = max(float(res.tips.force.max(initial=0.0)), 1.0)
    shaft, disk, blades = [], [], []
    for fi in picks:
        f = res.state[fi, :ns]
        x = res.state[fi, ns:ns + count * nb].reshape(count, nb)
        cen, sl = geometry.disk_state(shaft_basis, f, rotor.disk_position)
        shaft.append(geometry.shaft_line(shaft_basis, f, z, scale))
        disk.append(geometry.disk_rim(rotor, cen, sl, scale=scale))
        theta = float(res.state[fi, -2])
        if count == 0:  # no blade row
            blades.append(np.zeros((0, 2, 3)))
        elif res.model.rod is None:  # blade_points scales every displacement: its eta given / scale is true
            blades.append(geometry.blade_lines(rotor, bb, cen, sl, x / scale, theta, scale=scale))
        else:
            blades.append(geometry.exact_blade_lines(rotor, res.model.rod, cen, sl, x, theta, scale))
    return ReplayFrames(time=t[picks], shaft=np.array(shaft), disk=np.array(disk), blades=np.array(blades),
                        colours=load_colours(res.tips.force[picks], load_scale),
                        orbit=res.disk_centre()[picks] * 100.0 / rotor.outer_radius)


def send_replay(rec: rr.RecordingStream, origin: str, frames: ReplayFrames) -> None:
    """The replay's frames under ``origin`` in one call per entity (``send_columns``), the strips given as
    one (strips, points, 3) array each: Rerun's numpy path (a list of arrays is converted strip by strip,
    1.2 s for the blades of 600 frames against 6 ms)."""
    times = [rr.TimeColumn("time", duration=frames.time)]
    n = len(frames.time)
    rec.send_columns(f"{origin}/shaft", indexes=times, columns=rr.LineStrips3D.columns(
        strips=frames.shaft, colors=np.tile([30, 144, 255, 255], (n, 1)).astype(np.uint8)).partition([1] * n))
    rec.send_columns(f"{origin}/disk", indexes=times, columns=rr.LineStrips3D.columns(
        strips=frames.disk, colors=np.tile([200, 200, 50, 255], (n, 1)).astype(np.uint8)).partition([1] * n))
    blades = frames.blades.shape[1]
    if blades == 0:  # no blade row
        return
    rec.send_columns(f"{origin}/blades", indexes=times, columns=rr.LineStrips3D.columns(
        strips=frames.blades.reshape(n * blades, -1, 3),
        colors=frames.colours.reshape(n * blades, 4)).partition([blades] * n))


def log_replay(rec: rr.RecordingStream, res: TransientResult, rotor: Rotor, disc: Discretisation,
               display: TransientDisplay) -> None:
    """The 3D replay twice, with the shaft's displacement times ``display.replay_magnification`` and at
    true scale, and the disk's point on the orbit."""
    true = replay_frames(res, rotor, disc, display.replay_frames, 1.0)
    send_replay(rec, "replay_true_scale", true)
    send_replay(rec, "replay", replay_frames(res, rotor, disc, display.replay_frames, display.replay_magnification))
    n = len(true.time)
    rec.send_columns("orbit/disk", indexes=[rr.TimeColumn("time", duration=true.time)],
                     columns=rr.Points2D.columns(positions=true.orbit, radii=np.full(n, 0.05)).partition([1] * n))


#: how each kind of event shows in the log (Rerun's levels)
EVENT_LEVELS = {"blade_loss": "WARN", "contact_start": "INFO", "contact_end": "DEBUG", "euler_load": "WARN",
                "bearing_failure": "ERROR", "diverged": "ERROR", "peak_disk_radial": "INFO",
                "peak_contact_load": "INFO"}


def event_text(kind: str, name: str, value: float, unit: str) -> str:
    """An event in words: what, where, and its value with the unit (if it has one)."""
    what = {"blade_loss": "blade lost", "contact_start": "contact starts", "contact_end": "contact ends",
            "euler_load": "tip load passes the rotating Euler load", "bearing_failure": "bearing fails",
            "diverged": "run diverged", "peak_disk_radial": "peak disk-centre movement",
            "peak_contact_load": "peak contact load"}.get(kind, kind)
    return f"{name}: {what}" + (f" ({value:.4g} {unit})" if np.isfinite(value) else "")


def log_events(rec: rr.RecordingStream, events: pd.DataFrame) -> None:
    """The events table as a log on the timeline (``/events``), one entry each at its time: the blade
    loss, contacts, buckling, bearing failures, divergence and the two peaks."""
    ev = events[np.isfinite(events.time.to_numpy(dtype=float))].sort_values("time", kind="stable")
    if ev.empty:
        return
    text = [event_text(k, n, float(v), u) for k, n, v, u in zip(ev.kind, ev.name, ev.value, ev.unit, strict=True)]
    rec.send_columns("events", indexes=[rr.TimeColumn("time", duration=ev.time.to_numpy(dtype=float))],
                     columns=rr.TextLog.columns(text=text, level=[EVENT_LEVELS.get(k, "INFO") for k in ev.kind]))


def record(job: Job, sim: Simulation, ts: pd.DataFrame, events: pd.DataFrame, display: TransientDisplay) -> None:
    """Write ``transient.rrd`` of the simulation into the job: its series, events, orbit and replay."""
    path = job.out_dir / "transient.rrd"
    res = sim.result
    with recording(path, "tiprub", job.recording_id, blueprint(display.replay_magnification), job.meta) as rec:
        log_series(rec, res, ts)
        log_events(rec, events)
        if sim.case.casing:
            log_orbit_and_case(rec, res, sim.rotor, sim.case.clearance)
        log_replay(rec, res, sim.rotor, sim.disc, display)
    job.written.append(path)
