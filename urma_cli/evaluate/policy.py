"""A trained run's actor as a deterministic policy (the mean action), usable on any robot set.

The network is rebuilt from the run's ``config.yaml`` and the checkpoint's side file
(architecture, ``j_max``, ``f_max``, training robot list) and the parameters are restored from
the newest checkpoint (msgpack, checksum verified).

Robots outside the training set:

- ``urma``: no parameter depends on the number of joints, feet or robots, so any robot works
  (zero-shot transfer).
- ``multi_head`` and ``single``: their input and output layers have the padded sizes of the
  training set, so observations are zero-padded to the training ``J_max``/``F_max`` (exactly
  what the padding inside training does); a robot with more joints or feet is refused.
- ``padding``: additionally the one-hot robot id is defined over the training robots only, so
  the env's robot index is mapped to the training index, and robots the run was not trained on
  are refused with a clear error (there is no meaningful one-hot for them).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import flax.serialization
import jax
import numpy as np

from ..env.types import Observation, observation_shapes
from ..errors import UrmaError
from ..learn import networks
from ..learn.checkpoint import read_meta, read_weights
from ..learn.config import TrainConfig
from .runs import RunInfo, curriculum_position


def zero_observation(batch: int, j: int, f: int):
    """An all-zero ``Observation`` of the given padded sizes (network initialisation)."""
    shape = observation_shapes(batch, j, f)
    masks = {"joint_mask": np.ones(shape["joint_mask"], bool), "foot_mask": np.ones(shape["foot_mask"], bool),
             "robot_id": np.zeros(batch, np.int32), "morph_group": np.zeros(batch, np.int32)}
    return Observation(**{k: masks[k] if k in masks else np.zeros(shape[k], np.float32) for k in Observation._fields})


def pad_observation(obs, j_max: int, f_max: int, robot_id: np.ndarray | None = None):
    """Zero-pad the joint and foot axes of ``obs`` to ``j_max``/``f_max`` (masks False) and
    optionally replace the robot ids."""
    B, J = obs.joint_obs.shape[:2]
    F = obs.foot_obs.shape[1]
    if J > j_max or F > f_max:
        raise ValueError(f"cannot pad {J} joints / {F} feet to {j_max} / {f_max}")

    def pad(x, n, axis=1):
        if x.shape[axis] == n:
            return x
        width = [(0, 0)] * x.ndim
        width[axis] = (0, n - x.shape[axis])
        return np.pad(np.asarray(x), width)

    return obs._replace(
        joint_obs=pad(obs.joint_obs, j_max), joint_desc=pad(obs.joint_desc, j_max),
        joint_mask=pad(obs.joint_mask, j_max), foot_obs=pad(obs.foot_obs, f_max),
        foot_desc=pad(obs.foot_desc, f_max), foot_mask=pad(obs.foot_mask, f_max),
        robot_id=obs.robot_id if robot_id is None else robot_id.astype(np.int32))


def load_params(checkpoint, meta: dict | None = None) -> dict:
    """The network parameters of a checkpoint (msgpack, SHA-256 checked), without building
    an optimiser or initialising a network (initialisers compile one by one on CPU)."""
    meta = meta if meta is not None else read_meta(checkpoint)
    pack, blob = read_weights(checkpoint, meta)
    try:
        state = flax.serialization.msgpack_restore(blob)
    except Exception as exc:
        raise UrmaError(f"unreadable checkpoint weights ({str(exc).splitlines()[0][:120]})", path=pack) from None
    if not isinstance(state, dict) or "params" not in state:
        raise UrmaError("checkpoint weights hold no parameters", path=pack)
    bad = _nonfinite_leaves(state["params"])
    if bad:
        raise UrmaError(f"checkpoint parameters are not finite ({', '.join(bad[:3])}"
                        f"{' ...' if len(bad) > 3 else ''})", path=pack)
    return state["params"]


def _nonfinite_leaves(tree, prefix: str = "") -> list[str]:
    """Dotted names of the float arrays of a nested dict that hold NaN or inf."""
    if isinstance(tree, dict):
        return [n for k, v in tree.items() for n in _nonfinite_leaves(v, f"{prefix}{k}.")]
    x = np.asarray(tree)
    return [prefix.rstrip(".")] if np.issubdtype(x.dtype, np.floating) and not np.isfinite(x).all() else []


class Policy:
    """Deterministic actor of a run: ``policy.bind(robot_names, J, F)`` then ``policy(obs)``."""

    def __init__(self, run: RunInfo):
        self.run = run
        self.cfg = TrainConfig.from_dict(run.train)
        meta = read_meta(run.checkpoint)
        net_rec = run.config.get("network") or {}
        self.arch = str(meta.get("arch", self.cfg.arch))
        self.j_max = int(meta.get("j_max", net_rec.get("j_max", 0)))
        self.f_max = int(meta.get("f_max", net_rec.get("f_max", 1)))
        self.train_robots = list(meta.get("robots", self.cfg.robots))
        self.steps_per_robot = int(meta.get("steps_per_robot", 0))
        # where the run's reward curriculum stands (a fine-tuning run continues its parent's)
        self.curriculum_steps = curriculum_position(run.config, self.steps_per_robot)
        if self.j_max <= 0:
            raise UrmaError("checkpoint does not record j_max", path=run.checkpoint)
        # the baselines' widths are sized per robot set at training time (config.yaml: network)
        widths = {}
        if net_rec.get("head_width"):
            widths["head_width"] = int(net_rec["head_width"])
        if net_rec.get("padding_core"):
            widths["padding_core"] = tuple(int(w) for w in net_rec["padding_core"])
        layer_norm = bool(net_rec.get("layer_norm", self.cfg.layer_norm))
        widths["decoder_readout"] = bool(net_rec.get("decoder_readout", self.cfg.decoder_readout))
        widths["std_head"] = str(net_rec.get("std_head", self.cfg.std_head))
        widths["desc_contrast"] = bool(net_rec.get("desc_contrast", self.cfg.desc_contrast))
        widths["actor_lin_vel"] = bool(net_rec.get("actor_lin_vel", self.cfg.actor_lin_vel))
        self.net = networks.ActorCritic(networks.NetworkConfig(arch=self.arch, layer_norm=layer_norm, **widths),
                                        j_max=self.j_max, num_robots=len(self.train_robots))
        self.params = load_params(run.checkpoint, meta)
        try:  # shapes and structure must fit the network the run describes
            jax.eval_shape(lambda p, o: self.net.apply(p, o, method="policy"), self.params,
                           zero_observation(2, self.j_max, self.f_max))
        except Exception as exc:
            raise UrmaError(f"checkpoint does not fit a {self.arch} network "
                            f"({str(exc).splitlines()[0][:160]})", path=run.checkpoint) from None
        self._mean = jax.jit(lambda p, o: self.net.apply(p, o, method="policy")[0])
        self._bound: dict[str, Any] | None = None

    @property
    def actor_params(self) -> dict:
        return self.params["params"]["actor"]

    def check_robots(self, robots: Sequence[str], j: int, f: int) -> None:
        """Refuse robot sets this architecture cannot act for (see the module docs)."""
        if self.arch == "urma":
            return
        if j > self.j_max or f > self.f_max:
            raise UrmaError(f"the {self.arch} run {self.run.label} was built for at most {self.j_max} joints and "
                            f"{self.f_max} feet; the robots {', '.join(robots)} need {j} and {f} "
                            "(only URMA handles any number of joints)")
        if self.arch == "padding":
            unknown = [r for r in robots if r not in self.train_robots]
            if unknown:
                raise UrmaError(f"the padding baseline's one-hot robot id covers its training robots only "
                                f"({', '.join(self.train_robots)}); it cannot act for {', '.join(unknown)} "
                                "(URMA can: it needs no robot id)")

    def bind(self, robots: Sequence[str], j: int, f: int) -> Policy:
        """Prepare acting for envs of ``robots`` (env order) with ``j``/``f`` padded joints/feet."""
        self.check_robots(robots, j, f)
        remap = np.array([self.train_robots.index(r) if r in self.train_robots else 0 for r in robots], np.int32)
        self._bound = {"robots": list(robots), "j": j, "f": f, "remap": remap}
        return self

    def adapt(self, obs):
        """The env's observation as this network expects it (padding, robot ids)."""
        if self._bound is None:
            raise RuntimeError("Policy.bind() first")
        if self.arch == "urma":
            return obs
        ids = self._bound["remap"][np.asarray(obs.robot_id)]
        return pad_observation(obs, self.j_max, self.f_max, ids)

    def __call__(self, obs) -> np.ndarray:
        """Deterministic action (the Gaussian mean, clipped ±10) ``[B, J_env]``, 0 on padding."""
        j = obs.joint_obs.shape[1]
        self._refuse_nonfinite(obs, "observation")
        mean = np.asarray(self._mean(self.params, self.adapt(obs)))[:, :j]
        action = np.where(np.asarray(obs.joint_mask), mean, 0.0).astype(np.float32)
        if not np.isfinite(action).all():
            self._refuse_nonfinite(obs, "action", ~np.isfinite(action).all(axis=1))
        return action

    def _refuse_nonfinite(self, obs, what: str, bad_rows: np.ndarray | None = None) -> None:
        """One error naming the robots whose observation (or action) is NaN or inf: a simulation
        that blew up (e.g. an extreme --perturb) must not be averaged into a finite-looking result."""
        if bad_rows is None:
            bad_rows = np.zeros(obs.joint_obs.shape[0], bool)
            for x in obs:
                x = np.asarray(x)
                if x.ndim >= 1 and np.issubdtype(x.dtype, np.floating):
                    bad_rows |= ~np.isfinite(x.reshape(x.shape[0], -1)).all(axis=1)
        if not bad_rows.any():
            return
        names = (self._bound or {}).get("robots") or []
        ids = np.unique(np.asarray(obs.robot_id)[bad_rows])
        robots = ", ".join(names[i] if i < len(names) else str(i) for i in ids)
        hint = " (the simulation diverged; check the robot's model and any --perturb values)" \
            if what == "observation" else " (the policy's output overflowed)"
        raise UrmaError(f"non-finite {what} for {robots} in {int(bad_rows.sum())} of {len(bad_rows)} "
                        f"environments{hint}")
