"""Environment speed against raw batched MuJoCo physics; a thin wrapper of `urma bench env`.

    python benchmarks/bench_env.py --robots unitree_a1 --envs-per-robot 32 --seconds 5
    python benchmarks/bench_env.py --robots all --json
"""

from __future__ import annotations

import sys

from urma_cli.main import main

if __name__ == "__main__":
    sys.argv = ["urma", "bench", "env", *sys.argv[1:]]
    main()
