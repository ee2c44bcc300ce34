"""stability.rrd: the stability map as a tensor (least log decrement of the damped modes, parameter x
speed), the root locus (frequency and log decrement of the tracked modes) and the parametric growth
rates on the 'speed_rpm' timeline."""

from __future__ import annotations

import numpy as np
import pandas as pd
import rerun as rr
import rerun.blueprint as rrb

from ..build import RPM
from ..context import Job
from ..io.recording import recording, send_series


def blueprint() -> rrb.Blueprint:
    return rrb.Blueprint(rrb.Horizontal(
        rrb.Vertical(rrb.TensorView(origin="/map", name="Minimum log decrement (parameter x speed)"),
                     rrb.TimeSeriesView(origin="/parametric", name="Parametric growth rate [1/s]")),
        rrb.Vertical(rrb.TimeSeriesView(origin="/locus/frequency", name="Root locus: frequency [Hz]"),
                     rrb.TimeSeriesView(origin="/locus/log_decrement", name="Root locus: log decrement"))),
        collapse_panels=True)


def record(job: Job, data: dict, par: pd.DataFrame) -> None:
    """Write ``stability.rrd`` of the map ``data`` (speeds [rad/s], least decrements, tracked modes per
    parameter value) and the parametric table ``par`` into the job."""
    path = job.out_dir / "stability.rrd"
    with recording(path, "tiprub", job.recording_id, blueprint(), job.meta) as rec:
        rec.log("map/min_log_decrement", rr.Tensor(data["dmin"], dim_names=["parameter", "speed"]), static=True)
        rpm = np.round(data["speeds"] / RPM).astype(int)
        for value, tr in data["tracks"].items():
            tag = f"{value:g}".replace(".", "p").replace("-", "m")
            send_series(rec, f"locus/frequency/value_{tag}", "speed_rpm", rpm, tr.frequency, sequence=True)
            send_series(rec, f"locus/log_decrement/value_{tag}", "speed_rpm", rpm, tr.log_decrement, sequence=True)
        for amp, g in par[par.excitation_hz.notna()].groupby("amplitude"):
            send_series(rec, f"parametric/amplitude_{amp:g}".replace(".", "p").replace("+", ""), "speed_rpm",
                        np.round(g.speed_rpm).astype(int), np.nan_to_num(g.growth_rate_hb.to_numpy()), sequence=True)
    job.written.append(path)
