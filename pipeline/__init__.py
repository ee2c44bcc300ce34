"""tiprub pipeline: Hydra configs -> solver calls -> Parquet tables and Rerun recordings."""

from .dirnames import register as _register_resolvers

_register_resolvers()
