"""`python -m bubble_cosim sweep SWEEP.toml ...`: a sweep file on a Dask cluster."""
import sys

from ._dask import main

if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "sweep":
        del sys.argv[1]
    sys.exit(main())
