"""What each stage draws in the Rerun viewer: blueprints and the logging of a stage's results into its
``.rrd`` recording (``pipeline.io.recording`` writes the file)."""
