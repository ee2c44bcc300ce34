"""transient.rrd: the time series, the disk orbit (Fig. 12) and a 3D replay of the run (shaft line,
disk, the blades coloured by tip load, the case)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import rerun as rr
import rerun.blueprint as rrb

from solvers import geometry
from solvers.params import Rotor
from solvers.transient import TransientResult

from ..build import Discretisation, blade_basis_for
from ..context import Job
from ..io.recording import recording, send_series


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
    send_series(rec, "series/contact/tip_loads", "time", t, res.tips.force)
    send_series(rec, "series/speed/rpm", "time", t, ts.speed_rpm.to_numpy())
    send_series(rec, "series/bearings/loads", "time", t, res.bearing_load)
    for name in res.model.bearing_names:
        send_series(rec, f"series/bearings/displacement/{name}_v", "time", t, ts[f"bearing_v_{name}"].to_numpy())


def log_orbit_and_case(rec: rr.RecordingStream, res: TransientResult, rotor: Rotor, clearance: float) -> None:
    """The disk-centre orbit in per cent of R with the clearance circle, and the case [m] in 3D."""
    c = res.disk_centre()
    rec.log("orbit/path", rr.LineStrips2D([c * 100.0 / rotor.blades.tip_radius]), static=True)
    ring = np.linspace(0, 2 * np.pi, 181)
    rec.log("orbit/clearance", rr.LineStrips2D([np.column_stack([np.cos(ring), np.sin(ring)]) * clearance * 100
                                                 / rotor.blades.tip_radius], colors=[[200, 60, 60]]), static=True)
    case_r = rotor.blades.tip_radius + clearance
    rec.log("replay/case", rr.LineStrips3D([np.column_stack([case_r * np.cos(ring), case_r * np.sin(ring),
                                                            np.full(ring.size, rotor.shaft.length)])],
                                           colors=[[150, 150, 150]]), static=True)


def log_replay(rec: rr.RecordingStream, res: TransientResult, rotor: Rotor, disc: Discretisation, frames: int) -> None:
    """``frames`` frames of the 3D replay: shaft line, disk rim and blades (coloured by tip load)."""
    t = res.time
    c = res.disk_centre()
    bb = blade_basis_for(disc, rotor)
    ns, nb, count = res.model.ns, res.model.modes, res.model.count
    z = np.linspace(0.0, rotor.shaft.length, 40)
    shaft_basis = disc.shaft_basis_for(rotor.shaft.length)
    load_scale = max(float(res.tips.force.max()), 1.0)
    for fi in np.unique(np.linspace(0, len(t) - 1, frames).astype(int)):
        rec.set_time("time", duration=float(t[fi]))
        f = res.state[fi, :ns]
        x = res.state[fi, ns:ns + count * nb].reshape(count, nb)
        cen, sl = geometry.disk_state(shaft_basis, f)
        rec.log("replay/shaft", rr.LineStrips3D([geometry.shaft_line(shaft_basis, f, z)], colors=[[30, 144, 255]]))
        rec.log("replay/disk", rr.LineStrips3D([geometry.disk_rim(rotor, cen, sl)], colors=[[200, 200, 50]]))
        if res.model.rod is None:
            lines = geometry.blade_lines(rotor, bb, cen, sl, x, float(res.state[fi, -2]))
        else:
            lines = geometry.exact_blade_lines(rotor, res.model.rod, cen, sl, x, float(res.state[fi, -2]))
        rec.log("replay/blades", rr.LineStrips3D(list(lines), colors=load_colours(res.tips.force[fi], load_scale)))
        rec.log("orbit/disk", rr.Points2D([c[fi] * 100.0 / rotor.blades.tip_radius], radii=0.05))


def record(job: Job, res: TransientResult, ts: pd.DataFrame, rotor: Rotor, disc: Discretisation, clearance: float,
           frames: int) -> None:
    """Write ``transient.rrd`` of the run into the job (``clearance`` [m] of the case, replay ``frames``)."""
    path = job.out_dir / "transient.rrd"
    with recording(path, "tiprub", job.recording_id, blueprint(), job.meta) as rec:
        log_series(rec, res, ts)
        log_orbit_and_case(rec, res, rotor, clearance)
        log_replay(rec, res, rotor, disc, frames)
    job.written.append(path)
