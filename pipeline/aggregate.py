"""Sweep aggregation and the stiffness post-processing of Section 8.1 (Figs. 13-15).

Collects every job's ``summary.parquet`` and ``status.json`` of a Hydra sweep directory into
``sweep_summary.parquet`` (the job's overrides as columns; failed or incomplete jobs listed with
their status, not dropped), then derives the tables of Figs. 13-15 and the effective blade-segment
stiffness, each as Parquet, PNG and one ``stiffness.rrd``. Idempotent: it only reads the job
directories and rewrites its own outputs."""

from __future__ import annotations

import hashlib
import json
import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

from .grid import Grid, last_grid
from .io.atomic import atomic_path
from .io.tables import read_units, write_table
from .provenance import LIBRARIES, _version, git_commit
from .schema import unit_of

log = logging.getLogger(__name__)

OUTPUTS = ("sweep_summary", "fig13", "fig14", "fig15", "effective_stiffness")


def _job_number(path: Path) -> tuple[int, str]:
    head = path.name.split("_", 1)[0]
    return (int(head) if head.isdigit() else 1 << 30, path.name)


def job_dirs(sweep_dir: Path) -> list[Path]:
    """Job directories of a sweep (subdirectories holding Hydra's ``.hydra`` folder), by job number."""
    return sorted((p for p in Path(sweep_dir).iterdir() if p.is_dir() and (p / ".hydra").is_dir()), key=_job_number)


class UnreadableJobFile(ValueError):
    """A job's file that is not what tiprub writes (not YAML or JSON, or of the wrong shape): the job is
    listed as failed with this message, which names the file, and the sweep goes on."""


def json_object(path: Path) -> dict[str, Any]:
    """A JSON object read from ``path``, read as hostile: ``UnreadableJobFile`` naming the file if it is
    not JSON or not an object (``[]``, ``null``, a number)."""
    try:
        data = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise UnreadableJobFile(f"unreadable {path.name}: {' '.join(str(err).split())}") from err
    if not isinstance(data, dict):
        kind = "null" if data is None else type(data).__name__
        raise UnreadableJobFile(f"unreadable {path.name}: a JSON {kind}, not an object")
    return data


def _override_list(job: Path) -> list[str]:
    """The job's task overrides as Hydra wrote them (``.hydra/overrides.yaml``, a list of key=value
    strings; [] without the file); ``UnreadableJobFile`` if the file is not such a list."""
    path = job / ".hydra" / "overrides.yaml"
    if not path.exists():
        return []
    try:
        items = yaml.safe_load(path.read_text()) or []
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as err:
        raise UnreadableJobFile(f"unreadable .hydra/overrides.yaml: {' '.join(str(err).split())}") from err
    if not isinstance(items, list) or not all(isinstance(item, str) for item in items):
        raise UnreadableJobFile(".hydra/overrides.yaml: not a list of key=value overrides")
    return items


def _by_key(items: list[str]) -> dict[str, Any]:
    """Overrides ``key=value`` by key (a number or a flag parsed, anything else as typed)."""
    out = {}
    for item in items:
        if "=" in item and not item.startswith("hydra"):
            key, value = item.split("=", 1)
            key = key.lstrip("+~")
            try:
                parsed = yaml.safe_load(value)
            except yaml.YAMLError:
                parsed = value
            out[key] = parsed if isinstance(parsed, (int, float, bool, str)) else value  # a list: as typed
    return out


def _status(job: Path) -> dict[str, Any]:
    """The job's status: status.json of its transient; without one, job.json says whether it failed,
    was killed, or finished stages that have no transient (status 'done': nothing to aggregate). A file
    that is not what tiprub writes makes the job 'corrupt', with the file named."""
    path = job / "status.json"
    try:
        if path.exists():
            return json_object(path)
        info = job / "job.json"
        state = json_object(info) if info.exists() else {}
    except UnreadableJobFile as err:
        return {"status": "corrupt", "reason": str(err)}
    if state.get("status") in ("running", "failed"):
        return {"status": "failed", "reason": state.get("reason", "killed: job.json still says running")}
    stages = state.get("stages", [])
    if state.get("status") == "done" and isinstance(stages, list) and "transient" not in stages:
        return {"status": "done", "reason": f"stages {', '.join(map(str, stages))}: no transient"}
    return {"status": "missing", "reason": "no status.json (job did not finish)"}


#: job statuses that make a sweep exit 1 (a diverged job is a result; a stale one is not this grid's)
BAD_STATUSES = ("failed", "missing", "corrupt")


def _row(job: Path, grid: Grid | None, seen: list, units: dict[str, str]) -> dict[str, Any]:
    """A job's row of sweep_summary: name, overrides (prefixed 'override.'), status, reason, summary
    (its overrides appended to ``seen``, its summary's units added to ``units``)."""
    row: dict[str, Any] = {"job": job.name}
    st = _status(job)
    try:
        items = _override_list(job)
        seen.append(items)
        row.update({f"override.{k}": v for k, v in _by_key(items).items()})
        if grid is not None and not grid.contains(items):
            st = {"status": "stale", "reason": "not a job of the sweep's last invocation (its grid is in "
                                               "multirun.yaml): left over from an earlier grid"}
    except UnreadableJobFile as err:
        st = {"status": "corrupt", "reason": str(err)}
    row["job_status"] = str(st.get("status", "missing"))
    row["job_reason"] = str(st.get("reason", ""))
    summary = job / "summary.parquet"
    if summary.exists() and row["job_status"] not in ("corrupt", "stale"):
        try:
            row.update(summary_of(summary))
            for column, unit in read_units(summary).items():
                units.setdefault(column, unit)
        except Exception as err:  # a half-written or foreign file is reported, not trusted
            row["job_status"], row["job_reason"] = "corrupt", f"unreadable summary.parquet: {err}"
    elif row["job_status"] in ("ok", "diverged"):
        row["job_status"], row["job_reason"] = "missing", "no summary.parquet"
    if row["job_status"] in ("corrupt", "stale"):
        log.warning("%s: %s; listed as %s", job.name, row["job_reason"], row["job_status"])
    return row


def typed_overrides(df: pd.DataFrame) -> pd.DataFrame:
    """The override.* columns as their values' type: numbers as floats, flags as booleans (a job that
    does not set the key: NaN / None), anything else as text (a list, a group option)."""
    for col in (c for c in df.columns if c.startswith("override.")):
        values = df[col].dropna()
        if len(values) and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
            df[col] = pd.to_numeric(df[col]).astype(float)
        elif len(values) and all(isinstance(v, bool) for v in values):
            df[col] = df[col].astype("boolean")
        else:
            df[col] = df[col].map(lambda v: None if v is None or v != v else str(v))
    return df


@dataclass(frozen=True)
class Collected:
    """A sweep's jobs (one row each) and the units of their columns."""

    summary: pd.DataFrame
    units: dict[str, str]


def collect(sweep_dir: Path) -> Collected:
    """One row per job folder (``_row``); a job not of the grid of the sweep's last invocation is listed
    as 'stale' and left out of the figures, a job of it that has no folder as 'missing'. The units: the
    jobs' summary tables', the overrides' from their keys' rules (``schema.unit_of``)."""
    grid, seen, units = last_grid(sweep_dir), [], {}
    rows = [_row(job, grid, seen, units) for job in job_dirs(sweep_dir)]
    for num, items in grid.unstarted(seen) if grid is not None else []:
        rows.append({"job": f"{num}_(never started)", **{f"override.{k}": v for k, v in _by_key(list(items)).items()},
                     "job_status": "missing", "job_reason": "no job folder: the sweep stopped before this job "
                                                            "started (resume=true runs it)"})
    df = typed_overrides(pd.DataFrame(rows))
    units.update({c: unit_of(c[len("override."):]) for c in df.columns if c.startswith("override.")})
    return Collected(df, units)


def bad_jobs(summary: pd.DataFrame) -> pd.DataFrame:
    """The rows of jobs that failed, did not finish or whose files are corrupt (the sweep exits 1)."""
    return summary[summary.job_status.isin(BAD_STATUSES)] if not summary.empty else summary


def verdict(summary: pd.DataFrame, sweep_dir: Path) -> int:
    """Log the jobs that failed, did not finish or are corrupt (errors) and the stale ones (a warning),
    each with its reason; 1 when there is a bad job (the sweep's exit status), else 0."""
    if summary.empty:
        return 0
    stale = summary[summary.job_status == "stale"]
    if len(stale):
        log.warning("%d job folders of %s are not of the sweep's last grid and are left out of the figures: %s",
                    len(stale), sweep_dir, ", ".join(stale.job))
    bad = bad_jobs(summary)
    for job, status, reason in zip(bad.job, bad.job_status, bad.job_reason):
        log.error("job %s %s: %s", job, status, reason)
    if len(bad):
        log.error("%d of %d jobs failed, did not finish or are corrupt; the others' results and the sweep tables "
                  "are in %s (resume=true reruns only these)", len(bad), len(summary) - len(stale), sweep_dir)
    return 1 if len(bad) else 0


def summary_of(path: Path) -> dict[str, Any]:
    """A job's summary row, read as hostile: one row whose numbers (the columns of SUMMARY_UNITS and the
    bearings' peaks) are numbers; ValueError naming the column otherwise (a foreign table)."""
    table = pd.read_parquet(path)
    if len(table) != 1:
        raise ValueError(f"{len(table)} rows, not one")
    row = table.iloc[0].to_dict()
    for key, value in row.items():
        numeric = key in SUMMARY_UNITS or str(key).startswith(("peak_bearing_load", "peak_bearing_displacement"))
        if numeric and not (isinstance(value, (int, float, np.number)) and not isinstance(value, (bool, np.bool_))):
            raise ValueError(f"column {key} holds {value!r}, not a number")
    return row


def _units_of(df: pd.DataFrame, known: dict[str, str]) -> dict[str, str]:
    return {c: known.get(c, "-") for c in df.columns}


SUMMARY_UNITS = {"clearance": "m", "filler_stiffness": "N/m", "peak_disk_radial": "m", "peak_contact_load": "N",
                 "peak_transit_contact_load": "N", "time_at_peak_transit_contact": "s",
                 "time_at_peak": "s", "time_end": "s", "speed_at_peak_rpm": "rpm", "time_at_peak_contact": "s",
                 "first_peak_disk_radial": "m", "time_at_first_peak": "s", "speed_at_first_peak_rpm": "rpm",
                 "speed_at_peak_contact_rpm": "rpm", "max_tip_load": "N", "first_contact_time": "s",
                 "first_contact_duration": "s", "critical_tip_load_rotating": "N", "max_tip_deflection": "m",
                 "unbalance_force": "N", "tip_radius": "m"}


def figures(summary: pd.DataFrame) -> dict[str, pd.DataFrame]:
    """Figs. 13-15 and the effective stiffness from the usable jobs (status ok or diverged with data)."""
    ok = summary[summary.job_status.isin(["ok", "diverged"])].copy() if not summary.empty else summary
    out: dict[str, pd.DataFrame] = {}
    cols = ["clearance", "tip_radius", "peak_contact_load", "peak_disk_radial", "unbalance_force",
            "filler_stiffness", "job", "job_status"]
    if ok.empty or not set(cols) <= set(ok.columns):
        empty = pd.DataFrame(columns=["job", "clearance_ratio"])
        return {"fig13": empty, "fig14": empty, "fig15": empty, "effective_stiffness": empty}
    transit = "peak_transit_contact_load" in ok.columns  # jobs of older code have only the raw peak
    numbers = ["clearance", "tip_radius", "peak_contact_load", "peak_disk_radial", "unbalance_force",
               "filler_stiffness"] + (["peak_transit_contact_load"] if transit else [])
    ok = ok[cols + numbers[6:]].astype(dict.fromkeys(numbers, float))
    ok["clearance_ratio"] = ok.clearance / ok.tip_radius
    ok["load_ratio"] = ok.peak_contact_load / ok.unbalance_force
    ok["movement_ratio"] = ok.peak_disk_radial / ok.tip_radius
    air = ok[ok.filler_stiffness == 0.0].sort_values("clearance_ratio")
    out["fig13"] = air[["job", "job_status", "clearance_ratio", "load_ratio", "movement_ratio", "clearance",
                        "peak_contact_load", "peak_disk_radial"]].reset_index(drop=True)
    stiff = air.copy()
    beyond = stiff.peak_disk_radial - stiff.clearance
    stiff["effective_stiffness"] = np.where((beyond > 0) & (stiff.peak_contact_load > 0),
                                            stiff.peak_contact_load / beyond.where(beyond > 0, np.nan), np.nan)
    stiff["overshoot"] = beyond
    columns = ["job", "job_status", "clearance_ratio", "clearance", "overshoot", "effective_stiffness"]
    if transit:  # the same with the load averaged over the blade's axial transit (set by the structure)
        stiff["effective_stiffness_transit"] = np.where(
            (beyond > 0) & (stiff.peak_transit_contact_load > 0),
            stiff.peak_transit_contact_load / beyond.where(beyond > 0, np.nan), np.nan)
        columns.append("effective_stiffness_transit")
    out["fig14"] = stiff[columns].reset_index(drop=True)
    out["fig15"] = ok.sort_values(["filler_stiffness", "clearance_ratio"])[
        ["job", "job_status", "filler_stiffness", "clearance_ratio", "clearance", "load_ratio", "peak_contact_load"]] \
        .reset_index(drop=True)
    eff = air.copy()
    eff["stiffness_elastic"] = eff.peak_contact_load / (eff.peak_disk_radial - eff.clearance).where(
        eff.peak_disk_radial > eff.clearance, np.nan)
    eff["stiffness_with_air_gap"] = eff.peak_contact_load / eff.peak_disk_radial.where(eff.peak_disk_radial > 0,
                                                                                      np.nan)
    out["effective_stiffness"] = eff[["job", "job_status", "clearance", "peak_contact_load", "peak_disk_radial",
                                      "stiffness_elastic", "stiffness_with_air_gap"]].reset_index(drop=True)
    return out


def stiffness_peak(fig14: pd.DataFrame) -> float:
    """Clearance ratio of the interior maximum of the effective stiffness, by a parabola through the
    largest grid value and its neighbours; NaN without an interior maximum."""
    if "effective_stiffness" not in fig14:  # no transient jobs to aggregate
        return float("nan")
    d = fig14.dropna(subset=["effective_stiffness"]).sort_values("clearance_ratio")
    if len(d) < 3:
        return float("nan")
    y, x = d.effective_stiffness.to_numpy(), d.clearance_ratio.to_numpy()
    i = int(np.argmax(y))
    if i == 0 or i == len(y) - 1:
        return float("nan")
    c = np.polyfit(x[i - 1:i + 2], y[i - 1:i + 2], 2)
    return float(-c[1] / (2 * c[0])) if c[0] < 0 else float(x[i])


def _plot(figs: dict[str, pd.DataFrame], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
    f13, f14, f15 = figs["fig13"], figs["fig14"], figs["fig15"]
    if len(f13):
        ax[0].plot(f13.clearance_ratio, f13.load_ratio, "o-", label="contact load / unbalance force")
        a2 = ax[0].twinx()
        a2.plot(f13.clearance_ratio, f13.movement_ratio, "s--", color="C1", label="disk movement / R")
        a2.set_ylabel("disk movement / R")
        lines = ax[0].get_lines() + a2.get_lines()
        ax[0].legend(lines, [ln.get_label() for ln in lines], loc="upper center", fontsize="small")
    ax[0].set(title="Fig. 13 (no filler)", xlabel="clearance / R", ylabel="peak contact load / unbalance force")
    if len(f14):
        ax[1].plot(f14.clearance_ratio, f14.effective_stiffness / 1e6, "o-")
    ax[1].set(title="Fig. 14: effective stiffness", xlabel="clearance / R", ylabel="MN/m")
    for k, g in f15.groupby("filler_stiffness") if len(f15) else []:
        ax[2].plot(g.clearance_ratio, g.load_ratio, "o-", label=f"K_rub = {k / 1e6:g} MN/m")
    ax[2].set(title="Fig. 15", xlabel="clearance / R", ylabel="peak tip-rub load / unbalance force")
    if len(f15):
        ax[2].legend()
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)


def _record(figs: dict[str, pd.DataFrame], path: Path, provenance: dict[str, Any]) -> None:
    """stiffness.rrd: the figures' series against the clearance [um] (a sequence timeline: Rerun's
    timelines are integers or times), with the sweep's provenance."""
    import rerun as rr
    import rerun.blueprint as rrb

    from .io.recording import recording

    bp = rrb.Blueprint(rrb.Horizontal(*[rrb.TimeSeriesView(origin=f"/{k}", name=k) for k in ("fig13", "fig14",
                                                                                             "fig15")]))
    with recording(path, "tiprub", "stiffness", bp, provenance) as rec:
        for name, cols in (("fig13", ("load_ratio", "movement_ratio")), ("fig14", ("effective_stiffness",)),
                           ("fig15", ("load_ratio",))):
            df = figs[name]
            if df.empty:
                continue
            groups = df.groupby("filler_stiffness") if name == "fig15" else [("all", df)]
            for key, g in groups:
                seq = np.round(g.clearance.to_numpy() * 1e6).astype(np.int64)
                for col in cols:
                    index = rr.TimeColumn("clearance_um", sequence=seq)
                    rec.send_columns(f"{name}/{col}/{key}", indexes=[index],
                                     columns=rr.Scalars.columns(scalars=g[col].to_numpy(dtype=float)))


def output_files(sweep_dir: Path) -> list[Path]:
    """The aggregation's files that exist in ``sweep_dir``."""
    names = [f"{n}.parquet" for n in OUTPUTS] + ["stiffness.png", "stiffness.rrd"]
    return [sweep_dir / n for n in names if (sweep_dir / n).exists()]


def sweep_provenance(sweep_dir: Path) -> dict[str, Any]:
    """What the sweep tables carry: the sweep's ``multirun.yaml`` (its config and overrides), each
    job's config hash (from job.json), a hash over them, and the code and library versions."""
    hashes = {}
    for job in job_dirs(sweep_dir):
        try:
            hashes[job.name] = str(json_object(job / "job.json").get("config_hash", ""))
        except UnreadableJobFile:
            hashes[job.name] = ""
    multirun = sweep_dir / "multirun.yaml"
    return {"sweep_dir": str(sweep_dir), "config": multirun.read_text() if multirun.exists() else "",
            "config_hash": hashlib.sha256(json.dumps(hashes, sort_keys=True).encode()).hexdigest(),
            "job_config_hashes": hashes, "version": _version("tiprub"), "git_commit": git_commit(),
            "libraries": {name: _version(name) for name in LIBRARIES}}


def is_sweep(path: Path) -> bool:
    """A Hydra sweep directory: it has Hydra's multirun.yaml, or job subdirectories (with a .hydra
    folder) that are all named by their job number (``<num>_...``). A folder of single runs, such as
    outputs/runs, is not one."""
    if not path.is_dir():
        return False
    if (path / "multirun.yaml").exists():
        return True
    jobs = job_dirs(path)
    return bool(jobs) and all(_job_number(p)[0] < 1 << 30 for p in jobs)


def aggregate(sweep_dir: str | Path) -> dict[str, pd.DataFrame]:
    """Write sweep_summary and the Figs. 13-15 tables (Parquet), stiffness.png and stiffness.rrd into
    ``sweep_dir``; returns the tables. The previous ones are removed first, so that an aggregation that
    fails leaves none that look current."""
    sweep_dir = Path(sweep_dir)
    for old in output_files(sweep_dir):
        old.unlink(missing_ok=True)
    collected = collect(sweep_dir)
    summary = collected.summary
    meta = {**sweep_provenance(sweep_dir), "jobs": len(summary),
            "failed_jobs": bad_jobs(summary).job.tolist() if not summary.empty else [],
            "stale_jobs": summary[summary.job_status == "stale"].job.tolist() if not summary.empty else []}
    units = {**SUMMARY_UNITS, **collected.units, "job": "-", "job_status": "-", "job_reason": "-"}
    write_table(summary, sweep_dir / "sweep_summary.parquet", units=_units_of(summary, units),
                description="Every job of the sweep: overrides (override.*), status, and its summary row; failed "
                            "and incomplete jobs are listed with their status.", provenance=meta)
    figs = figures(summary)
    fig_units = {"clearance_ratio": "-", "load_ratio": "-", "movement_ratio": "-", "clearance": "m",
                 "peak_contact_load": "N", "peak_disk_radial": "m", "effective_stiffness": "N/m",
                 "filler_stiffness": "N/m", "stiffness_elastic": "N/m", "stiffness_with_air_gap": "N/m",
                 "overshoot": "m", "effective_stiffness_transit": "N/m"}
    norm = "forces / m_r Omega_0^2 (the unbalance force of the lost blade at the start); lengths / R"
    descriptions = {
        "fig13": "Fig. 13: peak radial contact load and peak disk-centre movement vs clearance / R (no filler); "
                 f"{norm}.",
        "fig14": "Fig. 14: effective stiffness = peak contact load / overshoot, overshoot = peak movement - "
                 "clearance (no filler); effective_stiffness_transit the same with the contact load averaged "
                 "over the blade's axial transit time 2 L / c_b. A small overshoot (a graze at the largest "
                 "clearances) makes the ratio ill-conditioned: read it with the overshoot column.",
        "fig15": f"Fig. 15: peak tip-rub load vs clearance / R for each filler stiffness K_rub; {norm}.",
        "effective_stiffness": "Effective blade-segment stiffness: peak contact load / (movement - clearance) "
                               "(elastic) and / movement (with the air-gap travel) (paper: 1749 and 190 MN/m at 5 cm).",
    }
    for name, df in figs.items():
        extra = {"normalisation": norm}
        if name == "fig14":
            extra["clearance_ratio_of_peak"] = stiffness_peak(df)
        write_table(df, sweep_dir / f"{name}.parquet", units=_units_of(df, fig_units), description=descriptions[name],
                    provenance=meta, extra=extra)
    try:
        _plot(figs, sweep_dir / "stiffness.png")
    except ImportError:
        log.warning("matplotlib is not installed: no stiffness.png")
    _record(figs, sweep_dir / "stiffness.rrd", meta)
    log.info("aggregated %d jobs of %s (%d failed, missing or corrupt; %d stale)", len(summary), sweep_dir,
             len(meta["failed_jobs"]), len(meta["stale_jobs"]))
    return {"sweep_summary": summary, **figs}
