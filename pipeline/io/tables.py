"""Parquet tables with units per column and provenance in the schema metadata."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq

from .atomic import atomic_path

META_PREFIX = "tiprub."


def write_table(df: pd.DataFrame, path: str | Path, *, units: dict[str, str], description: str,
                provenance: dict[str, Any], extra: dict[str, Any] | None = None) -> Path:
    """Write ``df`` to Parquet atomically.

    Every column must have a unit in ``units`` ('-' for dimensionless or labels); the unit
    goes in the field metadata (``{"unit": ...}``), and the description, the provenance
    (resolved config, hash, versions) and ``extra`` go in the schema metadata as JSON."""
    missing = [c for c in df.columns if c not in units]
    if missing:
        raise ValueError(f"table {Path(path).name}: no unit given for columns {missing}")
    table = pa.Table.from_pandas(df, preserve_index=False)
    fields = [f.with_metadata({"unit": units[f.name]}) for f in table.schema]
    meta = dict(table.schema.metadata or {})
    meta[f"{META_PREFIX}description".encode()] = description.encode()
    meta[f"{META_PREFIX}units".encode()] = json.dumps({c: units[c] for c in df.columns}).encode()
    for key, value in {**provenance, **(extra or {})}.items():
        text = value if isinstance(value, str) else json.dumps(value, default=str)
        meta[f"{META_PREFIX}{key}".encode()] = text.encode()
    table = table.cast(pa.schema(fields, metadata=meta))
    with atomic_path(path) as tmp:
        pq.write_table(table, tmp)
    return Path(path)


def read_metadata(path: str | Path) -> dict[str, str]:
    """The tiprub schema metadata of a Parquet file, keys without the prefix."""
    meta = pq.read_schema(path).metadata or {}
    return {k.decode()[len(META_PREFIX):]: v.decode() for k, v in meta.items()
            if k.decode().startswith(META_PREFIX)}


def read_units(path: str | Path) -> dict[str, str]:
    """Column -> unit of a tiprub Parquet file."""
    schema = pq.read_schema(path)
    return {f.name: (f.metadata or {}).get(b"unit", b"").decode() for f in schema}
