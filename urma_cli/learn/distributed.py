"""Data parallelism for the MJX trainer: one mesh axis ``env`` over all devices (all hosts).

Single host: ``make_mesh()`` puts every local device on the ``env`` axis; the environment state
(every leaf has the env batch as its leading axis) is sharded with
``NamedSharding(mesh, P('env'))``, the learner state (parameters, Adam moments) and the PPO
key are replicated with ``NamedSharding(mesh, P())``. The fully jitted iteration is compiled
with these shardings (``in_shardings`` / ``out_shardings``); XLA's SPMD partitioner then runs
each device's share of the environments and, because the PPO loss is a mean over the batch,
inserts the all-reduce that averages gradients across devices. Nothing else is needed: the
same program gives the single-device result up to floating-point reassociation.

Several hosts: call :func:`initialize` (``urma train --distributed`` or ``URMA_DISTRIBUTED=1``)
before JAX touches any device; it runs ``jax.distributed.initialize()``, which reads the
coordinator address, process count and process id from the environment of the cluster
(SLURM, Open MPI, Cloud TPU, or ``JAX_COORDINATOR_ADDRESS`` / ``JAX_NUM_PROCESSES`` /
``JAX_PROCESS_ID``). ``jax.devices()`` then lists the devices of every host and the mesh spans
them all. Every process must run the same command (same seed): the environment banks are then
identical, the initial state is produced by one jitted function with an ``env``-sharded output
(each host materialises only its own shard), and ``--envs-per-robot`` counts environments per
host (the global batch is ``envs_per_robot x hosts`` per robot). Only process 0 writes
checkpoints. Multi-host runs were not tested (no cluster was available); single-host
multi-device runs are tested on CPU with ``--xla_force_host_platform_device_count``.
"""

from __future__ import annotations

import os

ENV_AXIS = "env"
_initialized = False


def wants_distributed(flag: bool = False) -> bool:
    """``--distributed`` or the environment variable ``URMA_DISTRIBUTED`` (1/true/yes)."""
    return flag or os.environ.get("URMA_DISTRIBUTED", "").strip().lower() in ("1", "true", "yes", "on")


def initialize(flag: bool = False) -> bool:
    """Run ``jax.distributed.initialize()`` once when asked (see module docs). Returns whether it ran."""
    global _initialized
    if not wants_distributed(flag):
        return False
    if _initialized:
        return True
    import jax

    from ..errors import UrmaError

    try:
        jax.distributed.initialize()
    except Exception as exc:  # misconfigured cluster environment: the user's to fix
        raise UrmaError(f"--distributed: jax.distributed.initialize() failed: {str(exc).splitlines()[0]}") from None
    _initialized = True
    return True


def process_count() -> int:
    import jax

    return jax.process_count()


def make_mesh(num_devices: int | None = None):
    """A 1-D mesh ``('env',)`` over the first ``num_devices`` devices (default: all, all hosts)."""
    import jax
    import numpy as np
    from jax.sharding import Mesh

    from ..errors import UrmaError

    devices = jax.devices()
    if num_devices is not None:
        if num_devices < 1 or num_devices > len(devices):
            raise UrmaError(f"asked for {num_devices} devices; {len(devices)} available")
        devices = devices[:num_devices]
    return Mesh(np.asarray(devices), (ENV_AXIS,))


def env_sharding(mesh):
    """Leading (environment) axis split over the mesh."""
    from jax.sharding import NamedSharding, PartitionSpec

    return NamedSharding(mesh, PartitionSpec(ENV_AXIS))


def replicated(mesh):
    from jax.sharding import NamedSharding, PartitionSpec

    return NamedSharding(mesh, PartitionSpec())


def check_divisible(envs_per_robot: int, mesh) -> None:
    from ..errors import UrmaError

    d = mesh.devices.size
    if envs_per_robot % d:
        raise UrmaError(f"--envs-per-robot ({envs_per_robot}) must be a multiple of the number of devices ({d}) "
                        "so that every robot's environments split evenly")


def put_replicated(tree, mesh):
    import jax

    return jax.device_put(tree, replicated(mesh))


def put_env_sharded(tree, mesh):
    import jax

    return jax.device_put(tree, env_sharding(mesh))
