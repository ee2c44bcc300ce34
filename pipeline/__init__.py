"""tiprub pipeline: Hydra configs -> solver calls -> Parquet tables and Rerun recordings."""
