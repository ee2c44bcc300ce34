"""What a run and a sweep found, as the short table they end with (in the log and on the terminal):
the key results of each stage that ran, read back from the tables it wrote, and where they are.

Read as hostile like every file not just written: a table that cannot be read leaves its lines out
(and says so), it never stops the ending."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

#: a finding: (stage, quantity, value in words)
Finding = tuple[str, str, str]


def _read(path: Path) -> pd.DataFrame | None:
    try:
        return pd.read_parquet(path) if path.is_file() else None
    except Exception:  # noqa: BLE001 (a foreign or truncated file: no lines from it)
        return None


def _cm(x: float) -> str:
    return f"{100 * float(x):.3g} cm"


def transient_findings(out_dir: Path) -> list[Finding]:
    """Status, peak disk movement, peak contact load (raw and over the blade's transit), first contact."""
    df = _read(out_dir / "summary.parquet")
    if df is None or len(df) != 1:
        return []
    s = df.iloc[0]
    rows = [("transient", "status", f"{s.get('status')} at {float(s.get('time_end', np.nan)):.4g} s")]
    rows.append(("transient", "peak disk-centre movement",
                 f"{_cm(s.peak_disk_radial)} at {s.time_at_peak:.4g} s ({s.speed_at_peak_rpm:.0f} rpm); "
                 + (f"clearance {_cm(s.clearance)}" if s.clearance == s.clearance else "no case (rub=none)")))
    load = f"{s.peak_contact_load / 1e6:.3g} MN at {s.time_at_peak_contact:.4g} s"
    if "peak_transit_contact_load" in s:
        load += f" (over the blade's transit: {s.peak_transit_contact_load / 1e6:.3g} MN)"
    rows.append(("transient", "peak contact load", load if s.peak_contact_load > 0 else "none (no contact)"))
    first = float(s.get("first_contact_time", np.nan))
    rows.append(("transient", "first contact", "none" if not np.isfinite(first) else f"{first:.4g} s"))
    return rows


def modal_findings(out_dir: Path) -> list[Finding]:
    """The critical speeds and the lowest system modes at rest."""
    rows: list[Finding] = []
    crit = _read(out_dir / "critical_speeds.parquet")
    if crit is not None and len(crit):
        said = ", ".join(f"{f} {m}: {rpm:.0f} rpm" for f, m, rpm in
                         zip(crit.family, crit["mode"], crit.speed_rpm, strict=True))
        rows.append(("modal", "critical speeds", said))
    modes = _read(out_dir / "system_modes.parquet")
    if modes is not None and {"speed_rpm", "frequency_hz", "kind"} <= set(modes.columns):
        rest = modes[modes.speed_rpm == modes.speed_rpm.min()].sort_values("frequency_hz")
        said = ", ".join(f"{hz:.4g} Hz ({kind})" for hz, kind in
                         zip(rest.frequency_hz.head(4), rest.kind.head(4), strict=True))
        rows.append(("modal", "lowest system modes at rest", said))
    return rows


def stability_findings(out_dir: Path) -> list[Finding]:
    """The stability boundaries found (speed of onset per parameter value), or that there is none."""
    bounds = _read(out_dir / "boundaries.parquet")
    if bounds is None:
        return []
    speed = bounds[bounds.axis == "speed"] if "axis" in bounds else bounds.iloc[0:0]
    if not len(speed):
        return [("stability", "boundaries", "none in the map (stable, or unstable, everywhere)")]
    said = ", ".join(f"{v:g}: {rpm:.0f} rpm ({kind})" for v, rpm, kind in
                     zip(speed["value"], speed.speed_rpm, speed.kind, strict=True))
    return [("stability", f"boundaries along speed ({speed.parameter.iloc[0]})", said)]


FINDINGS = {"modal": modal_findings, "stability": stability_findings, "transient": transient_findings}


def run_table(out_dir: Path, stages: list[str], written: list[Path]) -> str:
    """The table a run ends with: each finding of the stages that ran, then the folder and its files."""
    rows: list[Finding] = []
    for stage in (s for s in stages if s in FINDINGS):
        try:
            rows += FINDINGS[stage](Path(out_dir))
        except Exception as err:  # noqa: BLE001 (a table of another shape: said, never fatal to the ending)
            rows.append((stage, "(not read)", f"{type(err).__name__}: {err}"))
    width = max((len(q) for _, q, _ in rows), default=0)
    lines = [f"  {stage:<10} {quantity:<{width}}  {value}" for stage, quantity, value in rows]
    names = sorted({p.name for p in written})
    return "\n".join(["results:", *lines, f"{len(names)} files in {out_dir}: {', '.join(names)}"])


#: the columns of a sweep's ending, with their headers (lengths in cm, loads in MN)
SWEEP_COLUMNS = {"job": "job", "job_status": "status", "clearance": "clearance [cm]",
                 "peak_disk_radial": "peak movement [cm]", "peak_contact_load": "peak load [MN]",
                 "peak_transit_contact_load": "transit load [MN]"}


def sweep_table(summary: pd.DataFrame, sweep_dir: Path, written: list[Path]) -> str:
    """The table a sweep ends with: one line per job (its number, the overrides that vary over the grid,
    status and the peaks), then the tables written."""
    if summary.empty:
        return f"sweep results: no job in {sweep_dir}"
    varying = [c for c in summary.columns if c.startswith("override.") and summary[c].nunique(dropna=False) > 1]
    cols = ["job", *varying, *(c for c in SWEEP_COLUMNS if c in summary.columns and c != "job")]
    view = summary[cols].copy()
    view["job"] = view.job.str.split("_", n=1).str[0]  # the number: the grid's values are the columns
    for col in ("clearance", "peak_disk_radial"):
        if col in view:
            view[col] = pd.to_numeric(view[col], errors="coerce") * 100
    for col in ("peak_contact_load", "peak_transit_contact_load"):
        if col in view:
            view[col] = pd.to_numeric(view[col], errors="coerce") / 1e6
    headers = {**SWEEP_COLUMNS, **{c: c[len("override."):] for c in varying}}
    text = view.rename(columns=headers).to_string(index=False, float_format=lambda x: f"{x:.4g}")
    names = ", ".join(sorted(p.name for p in written))
    return f"sweep results:\n{text}\ntables in {sweep_dir}: {names}"
