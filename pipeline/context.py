"""The job a stage runs in: where it writes, and what every output carries."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd
from omegaconf import DictConfig

from .io.tables import write_table
from .provenance import provenance


@dataclass
class Job:
    """Output directory, config and provenance of one pipeline job."""

    cfg: DictConfig
    out_dir: Path
    meta: dict[str, Any] = field(default_factory=dict)
    written: list[Path] = field(default_factory=list)
    #: where jobs of one sweep share stage results (pipeline.shared); None outside a multirun
    shared_dir: Path | None = None

    def __post_init__(self) -> None:
        self.out_dir = Path(self.out_dir)
        self.out_dir.mkdir(parents=True, exist_ok=True)
        if not self.meta:
            self.meta = provenance(self.cfg)

    @property
    def recording_id(self) -> str:
        return self.meta["config_hash"][:16]

    def table(self, name: str, df: pd.DataFrame, units: dict[str, str], description: str,
              extra: dict[str, Any] | None = None) -> Path:
        """Write ``<out_dir>/<name>.parquet`` with units and provenance."""
        path = write_table(df, self.out_dir / f"{name}.parquet", units=units, description=description,
                           provenance=self.meta, extra={"table": name, **(extra or {})})
        self.written.append(path)
        return path
