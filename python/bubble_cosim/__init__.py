"""Python helpers of bubble-cosim: `python -m bubble_cosim sweep SWEEP.toml` runs a sweep file's
cases on a Dask cluster (see bubble_cosim.sweep)."""
