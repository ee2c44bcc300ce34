"""One BLAS thread for tiprub's own numerical work unless the user chose: the matrices are a few hundred
rows, where threads cost more than they give (the modal stage took 4.6 s on one thread and 40.7 s with
the default two, issue 17). Set ``OPENBLAS_NUM_THREADS`` (or MKL's, OpenMP's) to choose another count;
the Slurm launcher sets its own.

Two ways, for two cases: imported first by ``pipeline.__main__`` (before numpy loads) this module sets
the variables for the command line's process and its children; ``limited()``, around every job's stages
(``pipeline.__main__.run_job``), limits the thread pools already loaded (threadpoolctl), for a job run
from Python (a notebook, a test) whose numpy started with the library's default."""

from __future__ import annotations

import contextlib
import os

#: the thread-count variables of the BLAS libraries numpy and scipy may load
THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "OMP_NUM_THREADS")

#: the thread counts the user's environment chose (before this module set its default)
CHOSEN = {name: os.environ[name] for name in THREAD_VARIABLES if name in os.environ}

#: the pipeline's thread count for its own small dense problems
THREADS = 1

for _name in THREAD_VARIABLES:
    os.environ.setdefault(_name, str(THREADS))


def limited() -> contextlib.AbstractContextManager:
    """The pipeline's thread count (THREADS) for the BLAS and OpenMP pools while the block runs; the
    pools as they are when the user's environment chose a count (CHOSEN)."""
    if CHOSEN:
        return contextlib.nullcontext()
    from threadpoolctl import threadpool_limits

    return threadpool_limits(limits=THREADS)


def describe() -> str:
    """The thread setting in words (for the log)."""
    if CHOSEN:
        return "BLAS threads as the environment chose (" + ", ".join(f"{k}={v}" for k, v in CHOSEN.items()) + ")"
    return f"BLAS threads: {THREADS} (tiprub's default; set OPENBLAS_NUM_THREADS to choose)"
