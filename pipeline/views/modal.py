"""modal.rrd: the Campbell curves and the unbalance response on the 'speed_rpm' timeline, and the mode
shapes at rest in 3D (Fig. 5): shaft line, disk, the blades and the disk-centre orbit."""

from __future__ import annotations

import numpy as np
import pandas as pd
import rerun as rr
import rerun.blueprint as rrb

from solvers import geometry, modal
from solvers.params import Rotor
from solvers.system import LinearModel

from ..build import Discretisation, blade_basis_for
from ..context import Job
from ..io.recording import recording, send_series
from ..settings import ModalSettings


def blueprint(mode_count: int) -> rrb.Blueprint:
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.TimeSeriesView(origin="/campbell", name="Campbell diagram [Hz] vs speed [rpm]"),
                rrb.TimeSeriesView(origin="/unbalance", name="Unbalance response at the station [m]"),
            ),
            rrb.Grid(*[rrb.Spatial3DView(origin=f"/modes/mode_{k}", name=f"Mode {k} (Fig. 5)")
                       for k in range(1, mode_count + 1)]),
            column_shares=[1, 1],
        ),
        collapse_panels=True,
    )


def record(job: Job, settings: ModalSettings, model: LinearModel, rotor: Rotor, disc: Discretisation,
           camp: pd.DataFrame, unb: pd.DataFrame) -> None:
    """Curves on the 'speed_rpm' timeline and mode shapes as 3D line strips, one .rrd."""
    path = job.out_dir / "modal.rrd"
    bp = blueprint(int(settings.mode_shape_count))
    with recording(path, "tiprub", job.recording_id, bp, job.meta) as rec:
        for (fam, mode), g in camp.groupby(["family", "mode"]):
            send_series(rec, f"campbell/{fam}_{mode}", "speed_rpm", g.speed_rpm.round().to_numpy(),
                        g.frequency_hz.to_numpy(), sequence=True)
        rpm = np.unique(camp.speed_rpm.round().to_numpy())
        send_series(rec, "campbell/1X", "speed_rpm", rpm, rpm / 60.0, sequence=True)
        for col in ("u_amplitude", "v_amplitude"):
            send_series(rec, f"unbalance/{col}", "speed_rpm", unb.speed_rpm.round().to_numpy(),
                        unb[col].to_numpy(), sequence=True)
        log_mode_shapes(rec, model, rotor, disc, int(settings.mode_shape_count),
                        float(settings.min_shaft_share))
    job.written.append(path)


def log_mode_shapes(rec: rr.RecordingStream, model: LinearModel, rotor: Rotor, disc: Discretisation,
                    count: int, threshold: float) -> None:
    """Each mode at rest (Fig. 5): shaft line, disk rim, blades (flexible model) and the disk-centre
    orbit; displacements scaled so that the largest is 0.3 m. Shaft-dominated modes first."""
    ms = modal.modes(model, 0.0, min_shaft_share=threshold)
    order = np.concatenate([np.flatnonzero(ms.shaft_share >= threshold), np.flatnonzero(ms.shaft_share < threshold)])
    z = np.linspace(0.0, rotor.shaft.length, 60)
    ns = 2 * model.basis.size
    flexible = model.blade_count > 0
    bb = blade_basis_for(disc, rotor) if flexible else None
    t = np.linspace(0.0, 2 * np.pi, 49)
    for rank, i in enumerate(order[:count]):
        shape = ms.shapes[:, i]
        phys = shape if model.to_physical is None else model.to_physical @ shape
        f_shaft = phys[:ns]
        line_c = geometry.shaft_line(model.basis, f_shaft, z)
        c, sl = geometry.disk_state(model.basis, f_shaft, rotor.disk_position)
        peak = max(np.abs(line_c[:, :2]).max(), np.abs(sl).max() * rotor.outer_radius)
        blades = model.physical_blades(shape[:, None])[:, :, 0] if flexible else None
        if flexible:
            peak = max(peak, np.abs(blades @ bb.evaluate(np.linspace(0, rotor.blades.length, 12))).max())
        scale = 0.3 / max(peak, 1e-30)
        base = f"modes/mode_{rank + 1}"
        kind = "shaft bending" if ms.shaft_share[i] >= threshold else "blade"
        label = f"mode {rank + 1} ({kind}): {ms.frequency[i]:.3f} Hz, whirl {ms.whirl[i]:+.2f}"
        rec.log(f"{base}/undeformed", rr.LineStrips3D([np.column_stack([0 * z, 0 * z, z])], colors=[[128, 128, 128]]),
                static=True)
        rec.log(f"{base}/shaft", rr.LineStrips3D([geometry.shaft_line(model.basis, f_shaft.real, z, scale)],
                                                 labels=[label], colors=[[30, 144, 255]]), static=True)
        rec.log(f"{base}/disk", rr.LineStrips3D([geometry.disk_rim(rotor, c.real, sl.real, scale=scale)],
                                                colors=[[200, 200, 50]]), static=True)
        orbit = np.array([(scale * c * np.exp(1j * a)).real for a in t])
        rec.log(f"{base}/disk_orbit", rr.LineStrips3D([np.column_stack([orbit, np.full(len(t), rotor.disk_position)])],
                                                      colors=[[255, 140, 0]]), static=True)
        if flexible:
            lines = geometry.blade_lines(rotor, bb, c.real, sl.real, blades.real, 0.0, scale=scale)
            rec.log(f"{base}/blades", rr.LineStrips3D(list(lines), colors=[[220, 60, 60]]), static=True)
        pts = [(0.0, 0.0, b.position) for b in rotor.bearings]
        rec.log(f"{base}/bearings", rr.Points3D(pts, radii=0.03, labels=[b.name for b in rotor.bearings]),
                static=True)
