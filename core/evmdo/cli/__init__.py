"""The ``evmdo`` command line (see :mod:`evmdo.cli.main`)."""

import os

# The models' matrices are small: threaded BLAS only adds overhead, and it oversubscribes the
# cores once studies run worker processes. Set before numpy loads; a user's own setting wins.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
