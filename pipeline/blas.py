"""One BLAS thread for a command-line job unless the caller chose (imported by ``pipeline.__main__``
before numpy loads): the matrices are a few hundred rows, where threads cost more than they give (the
modal stage took 4.6 s on one thread and 40.7 s with the default two, issue 17). Set
``OPENBLAS_NUM_THREADS`` (or MKL's, OpenMP's) to choose another count; the Slurm launcher sets its own."""

import os

#: the thread-count variables of the BLAS libraries numpy and scipy may load
THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "OMP_NUM_THREADS")

for _name in THREAD_VARIABLES:
    os.environ.setdefault(_name, "1")
