"""Blade-loss transient stage: run-down with tip rub (Sections 4, 7.2, 8.1; Figs. 8-12, 16).

Builds the transient's inputs from the config (``pipeline.build``), runs ``solvers.transient`` and
writes ``timeseries.parquet``, ``events.parquet``, ``summary.parquet``, ``status.json`` and
``transient.rrd`` (``pipeline.views.transient``) into the job directory."""

from __future__ import annotations

import json
import logging
import time
from dataclasses import dataclass

import numpy as np
import pandas as pd
from omegaconf import DictConfig

from solvers import transient
from solvers.params import Rotor
from solvers.system import BladedRotor

from .. import signals
from ..build import RPM, Discretisation, transient_display_from, transient_setup_from
from ..context import Job
from ..io.atomic import write_text
from ..io.failures import WriteFailed
from ..progress import Progress
from ..views.transient import record

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Simulation:
    """A transient of a config: the rotor, its discretisation, the bladed rotor, the rub case and the
    result (complete, diverged, or the part a stopped run had computed)."""

    result: transient.TransientResult
    rotor: Rotor
    disc: Discretisation
    bladed: BladedRotor
    case: transient.RubCase

    def summary(self) -> transient.RunSummary:
        return transient.summarise(self.result, self.case, self.rotor, self.bladed.forms)


class SimulationFailed(RuntimeError):
    """A run stopped by an exception; ``simulation`` holds the part it had computed."""

    def __init__(self, simulation: Simulation, cause: transient.TransientFailed):
        super().__init__(str(cause))
        self.simulation = simulation


def simulate(cfg: DictConfig, progress: bool = True) -> Simulation:
    """Build the transient of a validated config and run it (a progress bar on stderr if ``progress``).
    A run stopped by an exception or blown up numerically raises SimulationFailed with the part it had
    computed."""
    setup = transient_setup_from(cfg)
    options = setup.options
    bar = Progress("transient", options.duration, "s simulated", enabled=progress, fmt="{:.3f}")
    fault = cfg.debug.fault
    fault_here = fault != "none" and (cfg.debug.fault_job is None or cfg.debug.fault_job == _job_number())

    def tick(t: float, total: float) -> None:
        bar.update(t)
        if fault_here and t >= float(cfg.debug.fault_at) * total:
            inject_fault(fault)
        signals.raise_pending()  # a SIGTERM or SIGINT during the last kernel call stops the run here

    try:
        with signals.deferred():  # not inside the compiled kernel (``pipeline.signals``)
            check = not cfg.debug.skip_step_check
            res = transient.run(setup.model, setup.initial_state(), options, setup.integrator, progress=tick,
                                check_step=check, choice=setup.step(check))
    except transient.TransientFailed as err:
        raise SimulationFailed(Simulation(err.result, setup.rotor, setup.disc, setup.bladed, setup.case), err) from err
    finally:
        bar.close()
    return Simulation(res, setup.rotor, setup.disc, setup.bladed, setup.case)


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
    if kind != "sigterm":
        time.sleep(5)  # SIGKILL: the process ends here


def timeseries_table(res: transient.TransientResult) -> tuple[pd.DataFrame, dict[str, str]]:
    """The recorded samples as a table (and its units): time, speed, disk centre, contact totals, per
    blade tip load and deflection, per bearing load and displacement."""
    c = res.disk_centre()
    data = {
        "time": res.time, "speed_rpm": res.speed() / RPM, "theta": res.angle(),
        "disk_u": c[:, 0], "disk_v": c[:, 1], "disk_radial": np.hypot(c[:, 0], c[:, 1]),
        "total_contact_load": res.tips.force.sum(axis=1),
        "contact_count": (res.tips.force > 0).sum(axis=1).astype(np.int64),
        "friction_torque": res.tips.friction_torque.sum(axis=1), "plough_torque": res.tips.plough_torque.sum(axis=1),
    }
    units = {"time": "s", "speed_rpm": "rpm", "theta": "rad", "disk_u": "m", "disk_v": "m", "disk_radial": "m",
             "total_contact_load": "N", "contact_count": "-", "friction_torque": "N m", "plough_torque": "N m"}
    for j in range(res.model.count):
        data[f"tip_load_{j + 1}"] = res.tips.force[:, j]
        units[f"tip_load_{j + 1}"] = "N"
    for j in range(res.model.count):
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


SUMMARY_UNITS = {
    "status": "-", "clearance": "m", "filler_stiffness": "N/m", "rub": "-", "time_end": "s", "peak_disk_radial": "m",
    "time_at_peak": "s", "speed_at_peak_rpm": "rpm", "first_peak_disk_radial": "m", "time_at_first_peak": "s",
    "speed_at_first_peak_rpm": "rpm", "peak_contact_load": "N", "time_at_peak_contact": "s",
    "speed_at_peak_contact_rpm": "rpm", "peak_transit_contact_load": "N", "time_at_peak_transit_contact": "s",
    "max_tip_load": "N", "first_contact_time": "s",
    "first_contact_duration": "s", "blades_beyond_critical_load": "-", "critical_tip_load_rotating": "N",
    "max_tip_deflection": "m", "max_tip_deflection_ratio": "-", "bearings_failed": "-", "unbalance_force": "N",
    "tip_radius": "m", "time_step": "s", "step_limit": "s", "blade_model": "-",
}


def summary_row(s: transient.RunSummary) -> dict:
    """The summary table's row (speeds in rpm): peaks and the inputs of Figs. 13-15."""
    return {
        "status": s.status, "blade_model": s.blade_model, "clearance": s.clearance,
        "filler_stiffness": s.filler_stiffness, "rub": s.rub,
        "time_end": s.time_end,
        "peak_disk_radial": s.disk_radial.value, "time_at_peak": s.disk_radial.time,
        "speed_at_peak_rpm": s.disk_radial.speed / RPM,
        "first_peak_disk_radial": s.first_disk_radial.value, "time_at_first_peak": s.first_disk_radial.time,
        "speed_at_first_peak_rpm": s.first_disk_radial.speed / RPM,
        "peak_contact_load": s.contact_load.value, "time_at_peak_contact": s.contact_load.time,
        "speed_at_peak_contact_rpm": s.contact_load.speed / RPM,
        "peak_transit_contact_load": s.transit_contact_load.value,
        "time_at_peak_transit_contact": s.transit_contact_load.time,
        "max_tip_load": s.max_tip_load, "first_contact_time": s.first_contact_time,
        "first_contact_duration": s.first_contact_duration,
        "blades_beyond_critical_load": s.blades_beyond_critical_load,
        "critical_tip_load_rotating": s.critical_tip_load_rotating, "max_tip_deflection": s.max_tip_deflection,
        "bearings_failed": s.bearings_failed, "unbalance_force": s.unbalance_force, "tip_radius": s.tip_radius,
        "max_tip_deflection_ratio": s.max_tip_deflection_ratio,
        **{f"peak_bearing_load_{n}": v for n, v in s.peak_bearing_load.items()},
        **{f"peak_bearing_displacement_{n}": v for n, v in s.peak_bearing_displacement.items()},
    }


EVENT_UNITS = {"time": "s", "kind": "-", "index": "-", "name": "-", "value": "-", "unit": "-"}


def events_table(res: transient.TransientResult, s: transient.RunSummary) -> pd.DataFrame:
    """The run's events (the blade loss, contacts by blade, bearing failures, divergence) and its two peaks."""
    unb = res.model.kernel.unbalance
    lost = int(unb.removed_blade)
    rows = []
    if lost >= 0:  # the blade's own coordinates leave the model
        rows.append({"time": float(unb.loss_time), "kind": "blade_loss", "index": lost, "name": f"blade {lost + 1}",
                     "value": np.nan, "unit": "-"})
    elif unb.loss_moment > 0:  # the lost blade as the unbalance it leaves
        rows.append({"time": float(unb.loss_time), "kind": "blade_loss", "index": -1, "name": "disk",
                     "value": float(unb.loss_moment), "unit": "kg m"})
    for e in res.events:
        kind = e["kind"]
        name = (f"blade {e['index'] + 1}" if kind.startswith("contact") or kind == "euler_load" else
                res.model.bearing_names[e["index"]] if kind == "bearing_failure" else "disk")
        unit = "N" if kind != "diverged" else "m"
        rows.append({"time": e["time"], "kind": kind, "index": e["index"], "name": name, "value": e["value"],
                     "unit": unit})
    for peak, kind, unit in ((s.disk_radial, "peak_disk_radial", "m"), (s.contact_load, "peak_contact_load", "N")):
        rows.append({"time": peak.time, "kind": kind, "index": -1, "name": "disk", "value": peak.value, "unit": unit})
    return pd.DataFrame(rows, columns=list(EVENT_UNITS))


def write_outputs(job: Job, sim: Simulation) -> transient.RunSummary:
    """The stage's tables and recording of a simulation (complete, diverged, or the part a stopped run
    had computed); returns its summary."""
    res = sim.result
    summary = sim.summary()
    ts, units = timeseries_table(res)
    job.table("timeseries", ts, units, "Blade-loss transient: disk centre, speed, per-blade tip load and lateral "
              "tip deflection, bearing loads, contact count and torques, every transient.decimate steps.")
    events = events_table(res, summary)
    job.table("events", events, EVENT_UNITS,
              "Events of the transient: contact start/end per blade, bearing failures, divergence, peaks. index: "
              "0-based blade (or bearing) index, -1 for the disk; name: the blade numbered from 1 (blade 1 = index "
              "0), the bearing's name, or disk.")
    row = {**summary_row(summary), "time_step": res.step.step, "step_limit": res.step.limit}
    job.table("summary", pd.DataFrame([row]),
              {**SUMMARY_UNITS, **{k: "N" for k in row if k.startswith("peak_bearing_load")},
               **{k: "m" for k in row if k.startswith("peak_bearing_displacement")}},
              "Summary of the transient (one row): peaks, first contact and the inputs of Figs. 13-15.")
    record(job, sim, ts, events, transient_display_from(job.cfg))
    return summary


def finished_status(sim: Simulation, summary: transient.RunSummary, elapsed: float) -> dict:
    """status.json of a run that ended by itself (ok or diverged), with a warning when the tips went
    beyond the range of the modal blade."""
    res = sim.result
    status = {"status": res.status, "reason": res.reason, "wall_time": elapsed, **_reached(res)}
    log.info("transient: %s, %.3f s simulated in %.2f s, %d steps %s %.3g s (stability limit %.3g s), peak disk "
             "radial %.4f m, peak contact %.3f MN (%.3f MN over the blade's axial transit)", res.status, res.time[-1],
             elapsed, res.steps, _step_words(res.step), res.step.step, res.step.limit,
             summary.disk_radial.value, summary.contact_load.value / 1e6, summary.transit_contact_load.value / 1e6)
    warnings = []
    if summary.beyond_linear_blade:
        warnings.append(f"blade tip deflection {summary.max_tip_deflection_ratio:.2f} L is beyond the range of the "
                        f"linear blade with second-order shortening ({transient.LINEAR_BLADE_LIMIT} L)")
    if res.events_dropped:
        warnings.append(f"{res.events_dropped} events after the first {len(res.events)} are not in events.parquet "
                        "(the run's event store is full; the peaks and samples are complete)")
    for w in warnings:
        log.warning(w)
    if warnings:
        status["warnings"] = warnings
    status["events_dropped"] = int(res.events_dropped)
    return status


def _step_words(step: transient.StepChoice) -> str:
    """How the steps were taken, for the log: error-controlled below a ceiling, or a fixed step."""
    if step.adaptive:
        return f"error-controlled below a{' chosen' if step.automatic else ''} ceiling of"
    return f"of a {'chosen' if step.automatic else 'fixed'} step"


def _reached(res: transient.TransientResult) -> dict:
    """The simulated time, steps (accepted, rejected by the error control), right-hand-side evaluations
    and step data that a run reached (status.json)."""
    return {"simulated_time": round(float(res.time[-1]), 12), "steps": int(res.steps),
            "rejected_steps": int(res.rejected), "evaluations": int(res.evaluations), "step": res.step.metadata()}


def run(job: Job) -> None:
    """The blade-loss transient stage. A run stopped by an exception (SIGTERM, a fault) still writes
    the samples it had and a status 'failed' with the simulated time reached, then re-raises; so does a
    run whose outputs cannot be written (the status says which file and why: no space, no permission)."""
    t0 = time.perf_counter()
    status = {"status": "failed", "reason": "", "simulated_time": 0.0}
    try:
        try:
            sim = simulate(job.cfg, progress=True)
        except SimulationFailed as err:
            status.update(_reached(err.simulation.result), reason=err.simulation.result.reason)
            if err.simulation.result.time.size > 1:
                write_outputs(job, err.simulation)
            raise
        status.update(_reached(sim.result))
        status = finished_status(sim, write_outputs(job, sim), time.perf_counter() - t0)
        signals.raise_pending()  # a signal in the run's last kernel call: the outputs are written, then stop
    except Exception as err:  # a failed job writes what it has and a status, then the sweep goes on
        if isinstance(err, WriteFailed):  # after the run's own reason, if it has one
            status["reason"] = "; ".join(filter(None, [status["reason"], str(err)]))
        status["reason"] = status["reason"] or f"{type(err).__name__}: {err}"
        log.exception("transient failed")
        raise
    finally:
        write_text(job.out_dir / "status.json", json.dumps(status, indent=2))
        job.written.append(job.out_dir / "status.json")
