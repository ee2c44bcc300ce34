"""The refactor of issue 12 changed no result: the tables of the code before it (c7332dc, stored by
tests/reference/make_pre_refactor.py with the config keys of that time) against today's, with the old
keys mapped to the new ones by ``pipeline.schema.RENAMED``.

Tolerances (relative, with an absolute floor of the same factor times the column's largest value, so
that quantities at rounding level compare by scale; a relative error's floor is 1e-8, a log decrement's
1e-9 and a growth rate's 1e-10 1/s, above an undamped mode's rounding noise): the modal tables 1e-10,
Table 2 and the convergence table 1e-9 (the paper basis's sixth mode in Table 2, an ill-conditioned
eigenproblem, moves by 1.2e-10 between machines), Table 4 1e-8 (its Chebyshev reference of the rotating
blade, a collocation eigenproblem, by 5.6e-9), the stability map 1e-10 and its boundaries 1e-3 (a boundary is where
the least decrement crosses -1e-8, a value whose round-off, 1e-12, moves the root by 1e-4 of itself), the
tracked and listed modes' own columns only where they are defined (``well_defined_modes``); the transient
samples 1e-9 (the first 0.05 s of the default job at 5 cm and at 0.5 cm), the default job's summary and a
3-job sweep's tables 0.5 %. The other code paths of the kernel (speed laws, RK6, spin reaction, blade
removal, bearing failure, Hertz, filler cutting, ...) compare their samples before the first contact at
1e-9 (those whose tips press a soft lining from the start, all samples: at 1e-9, 1e-7 and, for the lining
that the tips cut, 1e-3, with the count of tips in contact to one: a tip that grazes the lining at a sample
is counted or not by round-off; this machine and the one that stored the reference differ there by 5e-4)
and their status: once a tip grazes the case the run amplifies round-off (the same code with one BLAS
thread and with two moves single tip loads by 100 % and the time of the peak contact by a revolution in
some of them), so a contact transient is compared where it is well conditioned.

Issue 13 then took every peak of a run from every step instead of the stored samples (the default job's
peak contact load 5.57 -> 5.93 MN, +6.4 %; the 3-job sweep's peaks by up to 5.7 %; a lining touched from
t = 0 has its first contact at 0, not after the first step), by design: the samples are still compared,
the summaries' and the sweep tables' columns derived from extremes (``EXTREMES``) and the events' peak
rows no more. Issue 15 added the events' euler_load rows (a tip's load passing its rotating Euler
load), issue 17 the blade_loss row, both left out of the comparison; issue 17 also typed the sweep's
override.* columns as their values (a number, was its text), compared as numbers. Issue 18 searched the
critical speeds beyond the Campbell diagram (the default job's forward 2 at 4169 rpm, above its 3000 rpm): the
rows within the diagram are compared, those beyond it aside."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest
from omegaconf import OmegaConf

from pipeline.__main__ import run_job
from pipeline.schema import RENAMED
from tests.conftest import ROOT, compose_config

REFERENCE = Path(__file__).resolve().parent / "reference" / "pre_refactor"
CASES = sorted(p.stem for p in REFERENCE.glob("*.json"))
#: (case prefix, table) -> relative tolerance; the first match wins
TOLERANCES = [("path_filler_friction", "timeseries", 1e-7), ("path_cutting", "timeseries", 1e-3),
              ("modal", "table2", 1e-9), ("modal", "convergence", 1e-9), ("modal", "table4", 1e-8),
              ("modal", None, 1e-10),
              ("stability", "boundaries", 1e-3), ("stability", None, 1e-10),
              ("sweep", None, 5e-3), (None, "summary", 5e-3),
              (None, "timeseries", 1e-9), (None, "events", 1e-9)]
#: kernel paths whose tips press a soft lining from the start (a smooth contact): compared whole
LINED = {"path_filler_friction", "path_full_rub", "path_cutting"}
#: columns whose values hold provenance or paths, not results
SKIP_COLUMNS = {"job"}
#: the columns made of a run's extremes, taken from every step since issue 13 (from the stored samples before)
EXTREMES = ("peak_", "time_at_", "speed_at_", "first_peak", "max_tip", "first_contact", "blades_beyond", "load_ratio",
            "movement_ratio", "effective_stiffness", "overshoot", "stiffness_")


def new_override(item: str) -> str:
    """An override with the keys of c7332dc in today's keys: a renamed key gets its new name; a key
    that became a config group (``transient.speed_profile=table``) selects the option."""
    prefix = item[: len(item) - len(item.lstrip("+~"))]
    key, sep, value = item[len(prefix):].partition("=")
    new = RENAMED.get(key)
    return f"{prefix}{new.key}{sep}{value}" if new is not None else item


def tolerance(case: str, table: str) -> float:
    for prefix, name, tol in TOLERANCES:
        if (prefix is None or case.startswith(prefix)) and (name is None or name == table):
            return tol
    raise KeyError((case, table))


def floor(col: str, rtol: float, scale: float) -> float:
    """The absolute tolerance of a column: ``rtol`` times its largest value; for a relative error (a - b) / b,
    whose round-off is that of a and b, at least ``REL_ERROR_FLOOR``; for log decrements and damping, and for
    growth rates, at least their rounding noise on an undamped mode (``DECREMENT_NOISE``, ``GROWTH_RATE_NOISE``)."""
    if col.startswith("rel_error"):
        return max(rtol, REL_ERROR_FLOOR)
    if "log_decrement" in col or "damping_ratio" in col:
        return max(rtol * scale, DECREMENT_NOISE)
    if col.startswith("growth_rate"):
        return max(rtol * scale, GROWTH_RATE_NOISE)
    if col == "contact_count" and rtol >= 1e-4:  # a tip within round-off of the lining at a sample: one either way
        return max(rtol * scale, 1.0)
    return rtol * scale


def compare(ref: dict, df: pd.DataFrame, rtol: float, where: str) -> None:
    """Every stored column of ``ref`` against ``df`` (thinned like the reference, as many rows), each to ``rtol``
    with the absolute ``floor`` of its kind."""
    for col, values in ref.items():
        if col in SKIP_COLUMNS:
            continue
        new = df[col].to_numpy()
        old = np.asarray(values)
        if col.startswith("override.") and new.dtype.kind == "f":  # stored then as text
            old = old.astype(float)
        if old.dtype.kind in "fi" and new.dtype.kind in "fi":
            scale = np.nanmax(np.abs(old)) if np.isfinite(old).any() else 0.0
            np.testing.assert_allclose(new.astype(float), old.astype(float), rtol=rtol, atol=floor(col, rtol, scale),
                                       equal_nan=True, err_msg=f"{where}.{col}")
        else:
            assert [str(v) for v in new] == [str(v) for v in old], f"{where}.{col}"


def without_extremes(table: str, ref: dict) -> dict:
    """The reference without the columns (and the events' rows) made of a run's extremes."""
    if table == "events":
        keep = [i for i, kind in enumerate(ref["kind"]) if not kind.startswith("peak_")]
        return {c: [v[i] for i in keep] for c, v in ref.items()}
    if table in ("summary", "sweep_summary", "fig13", "fig14", "fig15", "effective_stiffness"):
        return {c: v for c, v in ref.items() if not c.startswith(EXTREMES)}
    return ref


def before_first_contact(case: str, table: str, ref: dict) -> dict:
    """The rows of a kernel-path case that come before its first contact (all rows without contact);
    its summary reduced to the status."""
    if not case.startswith("path_") or (case in LINED and table != "summary"):
        return ref
    if table == "summary":
        return {"status": ref["status"]}
    load = np.asarray(ref["total_contact_load"])
    stop = int(np.argmax(load > 0)) if (load > 0).any() else load.size
    assert stop >= 3, f"{case}: contact from the first samples"
    return {c: v[:stop] for c, v in ref.items()}


#: the absolute floors of log decrements (and damping ratios) [-] and of growth rates [1/s]: an undamped mode's
#: value is rounding noise, up to 3.5e-11 and 3e-13 between machines, well below the solver's neutral
#: thresholds (``NEUTRAL_LOG_DECREMENT`` 1e-8, ``NEUTRAL_GROWTH_RATE`` 1e-9)
DECREMENT_NOISE, GROWTH_RATE_NOISE = 1e-9, 1e-10
#: the absolute floor of a relative error's comparison: the convergence tables' large bases (24 paper functions,
#: an ill-conditioned eigenproblem) give frequencies to about 2e-9 of themselves, machine to machine
REL_ERROR_FLOOR = 1e-8
#: per table whose rows are modes: (the columns of a mode's identity, the columns that name a mode within its
#: table, whether its branch is fixed at rest: the stability map tracks branches from the first speed)
MODE_TABLES = {
    "stability_map": (("frequency_hz", "real_part", "log_decrement", "whirl", "family", "shaft_share"),
                      ("value", "mode"), True),
    "system_modes": (("whirl", "family", "shaft_share", "nodal_diameter", "kind"), ("speed_rpm", "mode"), False),
    "campbell_all": (("whirl", "family", "shaft_share", "nodal_diameter", "kind"), ("speed_rpm", "mode"), False),
}


def well_defined_modes(table: str, ref: dict, full: pd.DataFrame) -> tuple[dict, dict, np.ndarray | None]:
    """Split a table of modes into the columns compared on every row and a mode's own columns, compared only
    where the mode is not one of a cluster of more than two equal frequencies: the identical blades' modes of
    several nodal diameters share a frequency (at rest, 28 of them at 42.8 Hz), and which of them holds a
    row, or which branch a tracked mode follows at speed (f +- k Omega), was the round-off of the eigen-solver
    on the machine that stored the reference (today both are fixed: by nodal diameter, and the branches
    leaving the cluster, ``stability.resolved_clusters``). Returns (all-row columns, mode columns, kept rows; None: the
    table has no modes)."""
    if table not in MODE_TABLES:
        return ref, {}, None
    columns, names, at_rest = MODE_TABLES[table]
    size = {}
    for key, g in full[full.speed_rpm == 0.0].groupby(names[0]) if at_rest else full.groupby("speed_rpm"):
        f = g.frequency_hz.to_numpy()
        for mode, fk in zip(g["mode"], f, strict=True):
            size[(key, mode)] = int((np.abs(f - fk) <= 1e-9 * abs(fk)).sum())
    keep = np.array([size[(a, m)] <= 2 for a, m in zip(ref[names[0]], ref["mode"], strict=True)])
    own = {c: list(np.asarray(ref[c], dtype=object)[keep]) for c in columns if c in ref}
    return {c: v for c, v in ref.items() if c not in columns}, own, keep


def thin(case: str, table: str, df: pd.DataFrame) -> pd.DataFrame:
    sys.path.insert(0, str(REFERENCE.parent))
    from make_pre_refactor import THIN

    return df.iloc[:: THIN.get(table, 1)].reset_index(drop=True)


#: what c7332dc had and today's defaults replaced (issue 13): the paper's model (conf/experiment/paper.yaml:
#: shaft basis, mode counts, frozen angles, no spin softening, Eq. 25 without the reaction, the paper's gap)
#: and the fixed step of 20 us (today: chosen for the model), and the contact then: a 1 GN/m penalty at the tip
#: (issue 15: the case's local stiffness, in series with the blade's axial stiffness for the modal blade)
THEN = {"model.shaft_basis": "paper", "model.shaft_modes": 6, "model.blade_modes": 4, "model.blade_angles": "frozen",
        "model.spin_softening": False, "speed.spin_reaction": False, "rub.tip_position": "paper",
        "integrator.method": "rk4", "integrator.step": 2e-5, "rub.case_stiffness": 1e9, "rub.blade_compliance": False}
#: the bearings then: today's groups fitted on the paper's model
THEN_BEARINGS = {"damped": "damped_paper", "rolling_element": "rolling_element_paper"}
#: what an experiment then fixed that it leaves to today's defaults
THEN_EXPERIMENTS = {"full_rub": {"integrator.step": 4e-5}}


def then_defaults(overrides: list[str]) -> list[str]:
    """The defaults of c7332dc for the keys that the case's config (its overrides and experiments) leaves
    at today's defaults, and the bearings fitted then."""
    now = compose_config([o.split(",")[0] for o in overrides if not o.startswith("hydra.")])  # a sweep's first job
    today = compose_config([])
    given = {o.split("=", 1)[0].lstrip("+~") for o in overrides}
    then = dict(THEN)
    for o in overrides:
        if o.startswith("+experiment="):
            for name in o.split("=", 1)[1].strip("[]").split(","):
                then.update(THEN_EXPERIMENTS.get(name, {}))
    out = [f"{k}={str(v).lower() if isinstance(v, bool) else v}" for k, v in then.items()
           if k not in given and OmegaConf.select(now, k) == OmegaConf.select(today, k)]
    if now.bearing.type in THEN_BEARINGS:
        out.append(f"bearing={THEN_BEARINGS[now.bearing.type]}")
    return out


def run_case(data: dict, out: Path) -> Path:
    overrides = [new_override(o) for o in data["overrides"]]
    overrides += then_defaults(overrides)
    if data["mode"] == "sweep":
        cmd = [sys.executable, "-m", "pipeline", "-m", *overrides, f"hydra.sweep.dir={out}"]
        done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=900)
        assert done.returncode == 0, done.stderr[-3000:]
    else:
        run_job(compose_config(overrides), out)
    return out


@pytest.mark.parametrize("case", CASES)
def test_results_equal_those_before_the_refactor(case, tmp_path):
    data = json.loads((REFERENCE / f"{case}.json").read_text())
    out = run_case(data, tmp_path / case)
    for table, ref in data["tables"].items():
        df = thin(case, table, pd.read_parquet(out / f"{table}.parquet"))
        if table == "events":  # the peaks (every step since issue 13), euler_load (15) and blade_loss (17) aside
            df = df[~df.kind.str.startswith("peak_") & ~df.kind.isin(["euler_load", "blade_loss"])].reset_index(
                drop=True)
        ref = without_extremes(table, ref)
        if table == "critical_speeds":  # found since issue 18 beyond the Campbell diagram too: those within it
            config = OmegaConf.create(pq.read_schema(out / f"{table}.parquet").metadata[b"tiprub.config"].decode())
            df = df[df.speed_rpm <= float(config.modal.campbell_max_rpm)].reset_index(drop=True)
        assert len(df) == len(next(iter(ref.values()))), f"{case}/{table}: {len(df)} rows"
        ref = before_first_contact(case, table, ref)
        full = pd.read_parquet(out / f"{table}.parquet")
        every_row, own, keep = well_defined_modes(table, ref, full)
        compare(every_row, df.iloc[: len(next(iter(ref.values())))], tolerance(case, table), f"{case}/{table}")
        if keep is not None:
            compare(own, df[keep].reset_index(drop=True), tolerance(case, table), f"{case}/{table}")
