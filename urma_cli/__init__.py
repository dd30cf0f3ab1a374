"""urma: onboard any legged robot and train one locomotion policy for all of them."""

import os

# OpenBLAS (NumPy's and SciPy's, which JAX's CPU linear algebra calls) on one thread unless the
# user says otherwise; read when the library loads, so set before NumPy is first imported. urma's
# BLAS work is small (the orthogonal initialisation's QR decompositions), and OpenBLAS's threads
# spin when the cores are taken (MuJoCo's threads, a second run, the tests' two processes): a
# 512x256 QR took 2.9 s instead of 9 ms beside one busy process on 2 cores.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

__version__ = "0.1.0"
