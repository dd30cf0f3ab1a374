"""Data parallelism over devices and processes, one design for both backends.

**The run.** Every process runs the same command with the same seed (``urma train ...
--distributed``). ``--envs-per-robot`` is the *global* number of environments per robot
(config.yaml, checkpoints, step counts and the learning-rate schedule are those of the global
batch, so a run can be resumed with another number of processes). With ``P`` processes and
``n`` environments per robot, process ``k`` simulates environments ``[k * n / P, (k + 1) * n / P)``
of every robot, the same rows of the one-process environment:

* CPU backend (``trainer.Trainer``): ``MultiRobotEnv(..., first_env=k * n / P)`` with
  ``n / P`` environments per robot. Every random number of an environment comes from its own
  stream, keyed by (seed, robot, environment index) (env/streams.py), and the policy's action
  noise of a row by ``fold_in(key, global env id)`` (``ppo.action_noise``); the env seed and
  every JAX key are drawn in the same order on every process. Process ``k``'s environments
  therefore follow exactly the trajectories that the same rows follow in a one-process run
  with ``n`` environments per robot (bit-identical as long as the parameters are).
* MJX backend (``jax_trainer.MjxTrainer``): one SPMD program over a mesh of every device of
  every process; each process builds the same (global) environment description and holds the
  device shards of its part of the ``env`` axis.

**The update** (``ppo.make_update_fn`` with ``axis_name``; :meth:`DataParallel.update`) runs
under ``jax.shard_map`` over the 1-D mesh ``('env',)`` of all devices: parameters, Adam state,
learning rate and key replicated (``P()``), the ``[T, B]`` batch split along the environments
(``P(None, 'env')``: every device holds all ``T`` steps of its environments; description
tables, one copy per device, ``P('env')``). Minibatches are drawn per environment
(``T // minibatches`` steps of every environment, permuted with a key folded with the
environment's global id), so a
process's minibatch is its share of the one-process minibatch, and every share has the same
size. Each shard computes the gradient of the mean loss over its share; ``lax.pmean`` of the
gradients is the gradient of the global minibatch mean. The statistics the update needs are
reduced the same way: the per-robot advantage mean and std (``ppo.normalize_advantages``:
``psum`` of counts, sums and squared deviations), the approx KL that drives the KL early stop
(and, after the iteration, the KL-adaptive lr factor), and every logged metric; each kind in
one packed collective per minibatch step (four in all), not one per parameter array. Adam
then applies the same step to the same parameters on every device, so the replicas, equal at
the start (process 0's initial or resumed state is broadcast), stay equal. Result: the
parameters after ``N`` iterations equal the one-process
run's up to float reassociation (tests/learn/test_distributed.py).

**Rollout statistics.** The CPU trainer gathers the per-environment episode ends, returns,
lengths, tracking sums and reward terms of every process once per iteration
(:func:`allgather_rows`, bit-exact float64) and puts them into the one-process row order, so
metrics.csv is the one the one-process run writes (up to float rounding). The stop request
(Ctrl-C / SIGTERM on any process) travels in the same gather: every process stops after the
same iteration.

**One writer.** Only process 0 writes the run folder (config.yaml, metrics.csv, tensorboard,
checkpoints, curves.png) and takes its lock; the others never open it for writing. Decisions
that read the folder (does it hold a run, which checkpoint to resume, the run's config) are
taken by process 0 and broadcast (:func:`agree`), a refusal included, and on resume the
learner state is broadcast from process 0 (:func:`broadcast_tree`), so the other processes
need no access to the folder.

**Same command.** The training options (all but ``--threads``) are compared across processes
at the start (:func:`check_same`); a process started with others is refused on every process.

**Failures.** :func:`initialize` starts ``jax.distributed`` with a heartbeat timeout
(``URMA_HEARTBEAT_TIMEOUT``, default 60 s; ``URMA_INIT_TIMEOUT``, default 300 s, bounds the
wait for all processes to join). A process that dies closes its gloo/NCCL connections: the
next collective of the others fails at once (:class:`PeerFailure`) and they exit with one
line (``urma: error: distributed run: another process of the run failed ...``, exit 2),
process 0 after saving the last completed iteration; JAX's shutdown barrier, which would wait
for the dead process, is skipped. A process that hangs without closing its connections is
declared dead by the coordination service after the heartbeat timeout, which terminates the
others. Either way no process waits forever.

**Environment.** Process count, id and coordinator come from ``JAX_NUM_PROCESSES``,
``JAX_PROCESS_ID`` and ``JAX_COORDINATOR_ADDRESS`` (host:port of process 0) when set, else
from JAX's cluster detection (SLURM, Open MPI). On CPU the collectives are gloo
(``jax_cpu_collectives_implementation``); on GPUs JAX uses NCCL.

Tested here (tests/learn/test_distributed.py): two processes on one machine over 127.0.0.1 (CPU
backend, gloo) against one process, and a killed process; the MJX mesh on two CPU devices of
one process. Checked by hand once: the MJX trainer in two processes (MJX on CPU) against one
(parameters within 1.3e-7 after 2 iterations). Not tested: several machines, GPUs, NCCL,
SLURM itself.
"""

from __future__ import annotations

import atexit
import json
import os
import sys
from collections.abc import Callable
from contextlib import contextmanager
from typing import Any

import jax
import numpy as np

from ..errors import UrmaError

ENV_AXIS = "env"
HEARTBEAT_TIMEOUT_S = 60
INIT_TIMEOUT_S = 300
_initialized = False
_failed = False


def wants_distributed(flag: bool = False) -> bool:
    """``--distributed`` or the environment variable ``URMA_DISTRIBUTED`` (1/true/yes)."""
    return flag or os.environ.get("URMA_DISTRIBUTED", "").strip().lower() in ("1", "true", "yes", "on")


def _env_int(name: str, default: int | None) -> int | None:
    raw = os.environ.get(name, "").strip()
    if not raw:
        return default
    try:
        return int(raw)
    except ValueError:
        raise UrmaError(f"{name} must be an integer (got {raw!r})") from None


def initialize(flag: bool = False) -> bool:
    """Start ``jax.distributed`` once when asked (see module docs). Returns whether it ran.

    Must run before JAX touches a device."""
    global _initialized
    if not wants_distributed(flag):
        return False
    if _initialized:
        return True

    num, pid = _env_int("JAX_NUM_PROCESSES", None), _env_int("JAX_PROCESS_ID", None)
    heartbeat = _env_int("URMA_HEARTBEAT_TIMEOUT", HEARTBEAT_TIMEOUT_S)
    try:
        jax.config.update("jax_cpu_collectives_implementation", "gloo")
        jax.distributed.initialize(coordinator_address=os.environ.get("JAX_COORDINATOR_ADDRESS") or None,
                                   num_processes=num, process_id=pid,
                                   initialization_timeout=_env_int("URMA_INIT_TIMEOUT", INIT_TIMEOUT_S),
                                   heartbeat_timeout_seconds=heartbeat)
    except Exception as exc:  # misconfigured cluster environment: the user's to fix
        raise UrmaError(f"--distributed: jax.distributed.initialize() failed: {_first_line(exc)} "
                        "(set JAX_COORDINATOR_ADDRESS=host:port of process 0, JAX_NUM_PROCESSES and "
                        "JAX_PROCESS_ID, or run under SLURM / Open MPI)") from None
    _initialized = True
    atexit.register(_exit_after_failure)  # runs before jax's own shutdown (atexit is LIFO)
    return True


def _exit_after_failure() -> None:
    """After a peer failed, skip JAX's shutdown barrier (it would wait for the dead process for
    the heartbeat timeout and then abort): the error is printed already, exit 2 now."""
    if _failed:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(2)


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


def process_count() -> int:
    return jax.process_count()


def process_index() -> int:
    return jax.process_index()


def is_writer() -> bool:
    """Process 0 writes the run folder; every other process never does."""
    return process_index() == 0


class PeerFailure(UrmaError):
    """A cross-process operation failed: another process of the run died or stopped responding."""


@contextmanager
def collective(what: str):
    """Turn a failed cross-process operation into one clear line (and a prompt exit 2)."""
    global _failed
    if process_count() == 1:
        yield
        return
    try:
        yield
    except UrmaError:
        raise
    except Exception as exc:
        if not _is_peer_failure(exc):  # a bug, not a lost process: let it show as what it is
            raise
        _failed = True
        raise PeerFailure(f"distributed run: another process of the run failed or stopped responding during "
                          f"{what} (this is process {process_index()} of {process_count()}: {_first_line(exc)})") \
            from None


# what gloo, NCCL and JAX's coordination service say when a peer is gone (XLA runtime errors)
_PEER_MARKERS = ("gloo", "nccl", "connection", "unavailable", "deadline_exceeded", "heartbeat", "coordination",
                 "barrier", "socket", "peer", "aborted", "cancelled")


def _is_peer_failure(exc: BaseException) -> bool:
    text = str(exc).lower()
    runtime = isinstance(exc, getattr(jax.errors, "JaxRuntimeError", RuntimeError))
    return runtime or any(m in text for m in _PEER_MARKERS)


# ---------------------------------------------------------------------- mesh and shardings
def make_mesh(num_devices: int | None = None):
    """A 1-D mesh ``('env',)`` over the first ``num_devices`` devices (default: all, all processes)."""
    from jax.sharding import Mesh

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
    d = mesh.devices.size
    if envs_per_robot % d:
        raise UrmaError(f"--envs-per-robot ({envs_per_robot}) must be a multiple of the number of devices ({d}) "
                        "so that every robot's environments split evenly")


def put_replicated(tree, mesh):
    """The same host values (every process passes them) as arrays replicated over ``mesh``;
    across processes through ``make_array_from_process_local_data`` (``device_put`` only
    accepts shardings of this process's devices)."""
    sharding = replicated(mesh)
    if sharding.is_fully_addressable:
        return jax.device_put(tree, sharding)

    def put(x):
        dtype = getattr(x, "dtype", None)
        if dtype is not None and jax.dtypes.issubdtype(dtype, jax.dtypes.prng_key):
            return jax.random.wrap_key_data(put(jax.random.key_data(x)), impl=jax.random.key_impl(x))
        if isinstance(x, jax.Array) and not x.is_fully_addressable:
            return x  # a global array already
        return jax.make_array_from_process_local_data(sharding, np.asarray(x))

    return jax.tree_util.tree_map(put, tree)


def put_env_sharded(tree, mesh):
    """Host values of the whole env batch, split over ``mesh`` (one process; tests)."""
    return jax.device_put(tree, env_sharding(mesh))


# ---------------------------------------------------------------------- the CPU backend's share
class Shard:
    """Process ``index`` of ``count``: its environments of a run with ``envs_per_robot`` (global)
    environments for each of ``num_robots`` robots, rows grouped by robot as in ``MultiRobotEnv``."""

    def __init__(self, envs_per_robot: int, num_robots: int, index: int = 0, count: int = 1):
        if envs_per_robot % count:
            raise UrmaError(f"--envs-per-robot ({envs_per_robot}) is the number of environments per robot of the "
                            f"whole run and must be a multiple of the number of processes ({count})")
        self.envs_per_robot, self.num_robots, self.index, self.count = envs_per_robot, num_robots, index, count
        self.local_envs = envs_per_robot // count
        self.first_env = index * self.local_envs

    def env_ids(self, index: int | None = None) -> np.ndarray:
        """Global row (one-process env) of each local row of process ``index`` (default: this one)."""
        k = self.index if index is None else index
        m, n = self.local_envs, self.envs_per_robot
        local = np.arange(self.num_robots * m)
        return ((local // m) * n + k * m + local % m).astype(np.int32)

    @property
    def global_robot_index(self) -> np.ndarray:
        return np.repeat(np.arange(self.num_robots), self.envs_per_robot).astype(np.int32)


def allgather_rows(rows: np.ndarray, scalars: np.ndarray, shard: Shard) -> tuple[np.ndarray, np.ndarray]:
    """Every process's ``rows`` [local envs, K] and ``scalars`` [S] (float64, sent bit-exact):
    returns ``(rows [global envs, K]`` in one-process row order, ``scalars [processes, S])``."""
    from jax.experimental import multihost_utils

    rows, scalars = np.ascontiguousarray(rows, np.float64), np.ascontiguousarray(scalars, np.float64)
    flat = np.concatenate([rows.ravel(), scalars.ravel()])
    with collective("the gather of the rollout statistics"):
        got = np.asarray(multihost_utils.process_allgather(flat.view(np.int32)))
    got = np.ascontiguousarray(got).view(np.float64).reshape(shard.count, -1)
    out = np.empty((shard.envs_per_robot * shard.num_robots,) + rows.shape[1:], np.float64)
    for k in range(shard.count):
        out[shard.env_ids(k)] = got[k, :rows.size].reshape(rows.shape)
    return out, got[:, rows.size:]


def any_process(flag: bool) -> bool:
    """Whether ``flag`` is true on any process (one tiny all-gather)."""
    from jax.experimental import multihost_utils

    if process_count() == 1:
        return bool(flag)
    with collective("the exchange of stop requests"):
        return bool(np.asarray(multihost_utils.process_allgather(np.asarray([int(flag)], np.int32))).any())


# ---------------------------------------------------------------------- agreement and broadcast
def broadcast_json(obj: Any) -> Any:
    """Process 0's JSON-serialisable ``obj`` on every process (the others pass anything)."""
    from jax.experimental import multihost_utils

    if jax.process_count() == 1:
        return obj
    data = np.frombuffer(json.dumps(obj).encode(), np.uint8) if jax.process_index() == 0 else np.zeros(0, np.uint8)
    with collective("a broadcast from process 0"):
        size = int(np.asarray(multihost_utils.broadcast_one_to_all(np.asarray([data.size], np.int32)))[0])
        buf = np.zeros(size, np.int32)
        buf[:data.size] = data  # int32 carriers: one byte each
        got = np.asarray(multihost_utils.broadcast_one_to_all(buf))
    return json.loads(got.astype(np.uint8).tobytes().decode())


def check_same(obj: Any, what: str) -> None:
    """Refuse, on every process, when the JSON-serialisable ``obj`` differs between processes."""
    import zlib

    from jax.experimental import multihost_utils

    if process_count() == 1:
        return
    digest = zlib.crc32(json.dumps(obj, sort_keys=True).encode()) & 0x7FFFFFFF
    with collective(f"the comparison of the processes' {what}"):
        got = np.asarray(multihost_utils.process_allgather(np.asarray([digest], np.int32))).ravel()
    if (got != got[0]).any():
        odd = ", ".join(str(k) for k in np.flatnonzero(got != got[0]))
        raise UrmaError(f"distributed run: process(es) {odd} run with other {what} than process 0; every "
                        "process must run the same command (--threads may differ)")


def agree(fn: Callable[[], Any]) -> Any:
    """``fn()`` on process 0, its result (JSON) or its refusal (UrmaError) on every process."""
    if jax.process_count() == 1:
        return fn()
    msg: dict[str, Any] = {}
    if jax.process_index() == 0:
        try:
            msg = {"ok": fn()}
        except UrmaError as exc:
            text = str(exc)
            if exc.path and text.startswith(f"{exc.path}: "):
                text = text[len(exc.path) + 2:]
            msg = {"error": text, "path": exc.path}
            broadcast_json(msg)
            raise
    msg = broadcast_json(msg)
    if "error" in msg:
        raise UrmaError(msg["error"], path=msg.get("path"))
    return msg["ok"]


def broadcast_tree(tree):
    """Process 0's arrays of ``tree`` on every process (same structure and shapes everywhere)."""
    from jax.experimental import multihost_utils

    if jax.process_count() == 1:
        return tree
    with collective("the broadcast of the learner state"):
        return jax.tree_util.tree_map(np.asarray, multihost_utils.broadcast_one_to_all(tree))


# ---------------------------------------------------------------------- the data-parallel update
def _batch_specs(batch):
    """Shard specs of a batch whose samples are ``[T, B, ...]``: split along B (the environments);
    description tables (tiled, one copy per device) along their rows."""
    from jax.sharding import PartitionSpec as P

    def spec(name, x):
        if x is None:
            return None
        if name.endswith("_table"):
            return P(ENV_AXIS)
        return jax.tree_util.tree_map(lambda _: P(None, ENV_AXIS), x)

    return type(batch)(*[spec(name, x) for name, x in zip(batch._fields, batch)])


def _shard_map(body, mesh, batch):
    """``body`` under ``shard_map``; the batch's samples arrive ``[T, B, ...]`` and are flattened
    back to this shard's ``[T * B_shard, ...]`` (time-major, what ``body`` expects)."""
    from jax.sharding import PartitionSpec as P

    def shard(state, batch, lr, key_data, env_ids):
        flat = lambda x: x.reshape((-1,) + x.shape[2:])  # noqa: E731
        batch = batch._replace(**{name: jax.tree_util.tree_map(flat, x) for name, x in zip(batch._fields, batch)
                                  if x is not None and not name.endswith("_table")})
        return body(state, batch, lr, jax.random.wrap_key_data(key_data), env_ids)

    # check_vma=False: the gradients are averaged explicitly (pmean), not by the transpose of an
    # implicit broadcast of the replicated parameters
    return jax.shard_map(shard, mesh=mesh, in_specs=(P(), _batch_specs(batch), P(), P(), P(ENV_AXIS)),
                         out_specs=(P(), P()), check_vma=False)


def _unflatten(batch, num_envs: int):
    """Samples ``[T * B, ...]`` (time-major) -> ``[T, B, ...]``; tables unchanged."""
    return batch._replace(**{name: jax.tree_util.tree_map(lambda a: a.reshape((-1, num_envs) + a.shape[1:]), x)
                             for name, x in zip(batch._fields, batch) if x is not None and not name.endswith("_table")})


def shard_mapped_update(body, mesh):
    """``update(state, batch, lr, key, env_ids)`` for use inside a jitted program (MJX): ``body``
    (``ppo.make_update_fn(..., axis_name=ENV_AXIS)``) under ``shard_map`` over ``mesh``, with
    state, lr and key replicated and the flat ``[T * B]`` batch and ``env_ids`` [B] split along
    the environments (each device gets all ``T`` steps of its environments)."""
    def update(state, batch, lr, key, env_ids):
        batch = _unflatten(batch, env_ids.shape[0])
        return _shard_map(body, mesh, batch)(state, batch, lr, jax.random.key_data(key), env_ids)

    return update


class DataParallel:
    """The PPO update of the CPU trainer as one ``shard_map`` over all processes' devices.

    ``body`` is ``ppo.make_update_fn(..., axis_name=ENV_AXIS)``. :meth:`update` takes this
    process's local batch (flat ``[T * B_local]``, time-major) and its environments' global ids,
    builds the global arrays (no data moves between processes: each contributes its own share),
    runs the update and returns the (replicated) new state and metrics as local values."""

    def __init__(self, body, mesh):
        self.mesh, self.body = mesh, body
        me = jax.process_index()
        self.local_devices = sum(1 for d in mesh.devices.flat if d.process_index == me)
        self._fns: dict = {}

    def update(self, state, batch, lr, key, env_ids):
        from jax.sharding import NamedSharding

        env_ids = np.asarray(env_ids, np.int32)
        tiles = lambda t: None if t is None else np.concatenate([np.asarray(t)] * self.local_devices)  # noqa: E731
        # every device holds its own copy of its process's description tables
        batch = batch._replace(joint_desc_table=tiles(batch.joint_desc_table),
                               foot_desc_table=tiles(batch.foot_desc_table))
        batch = _unflatten(jax.tree_util.tree_map(np.asarray, batch), len(env_ids))
        specs = _batch_specs(batch)
        structure = jax.tree_util.tree_structure(batch)
        if structure not in self._fns:
            self._fns[structure] = jax.jit(_shard_map(self.body, self.mesh, batch))
        put = lambda x, spec: jax.make_array_from_process_local_data(NamedSharding(self.mesh, spec), x)  # noqa: E731
        rep = replicated(self.mesh)
        glob = lambda tree: jax.tree_util.tree_map(  # noqa: E731
            lambda x: jax.make_array_from_process_local_data(rep, np.asarray(x)), tree)
        batch = jax.tree_util.tree_map(put, batch, specs)
        with collective("the PPO update"):
            state, metrics = self._fns[structure](glob(state), batch, glob(np.float32(lr)),
                                                  glob(np.asarray(jax.random.key_data(key))),
                                                  put(env_ids, env_sharding(self.mesh).spec))
            local = lambda x: x.addressable_data(0)  # noqa: E731
            state = jax.tree_util.tree_map(local, state)
            metrics = {k: float(np.asarray(local(v))) for k, v in metrics.items()}
        return state, metrics


def pad_tables(batch, rows: int):
    """The batch with its description tables padded to ``rows`` rows (repeats of row 0, never
    indexed), so that every process passes tables of the same shape."""
    if batch.desc_index is None:
        return batch
    pad = lambda t: t if t.shape[0] == rows else np.concatenate(  # noqa: E731
        [t, np.repeat(t[:1], rows - t.shape[0], axis=0)])
    return batch._replace(joint_desc_table=pad(np.asarray(batch.joint_desc_table)),
                          foot_desc_table=pad(np.asarray(batch.foot_desc_table)))
