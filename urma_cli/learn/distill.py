"""Policy distillation (DAgger) into URMA from per-robot teachers; PPO continues afterwards.

``urma distill --teacher RUN [--teacher RUN ...]`` trains an URMA student to reproduce the
deterministic actions (Gaussian means) of teacher runs, one teacher per robot (e.g. the
single-robot MLPs that walk with the cpu preset), on the states the student itself visits
(DAgger, Ross et al. 2011): each iteration rolls out the multi-robot env for T steps, every
environment acting with its teacher with probability ``beta`` (1 at the start, linearly to 0
over the first ``--teacher-decay`` of the budget) and with the student otherwise; every
visited observation is labelled with its robot's teacher mean action. The update regresses,
over E epochs x M minibatches with the PPO optimiser,

    loss = mean_j (mu_j(s) - mu_teacher_j(s))^2 + value_coef * 0.5 (V(s) - R)^2
           + LOG_STD_COEF * mean_j (log sigma_j - log sigma_teacher_j)^2

with R the GAE(lambda) returns of the rollout under the student's critic, so the run folder
ends with an actor, a critic and an action std that PPO can continue:
``urma train --resume --run-dir RUN`` (PPO from the distilled parameters; the run folder is an
ordinary one: config.yaml, metrics.csv, checkpoints, curves.png, and ``distill.yaml`` naming
the teachers). This is not the paper's training method (the paper trains URMA with PPO from
scratch); it exists because on a 2-core CPU URMA trained from scratch stands but does not
learn to track within the hours a session has (issue 10), while the single MLP learns to walk
in ~15 minutes per robot, and supervised regression teaches URMA a joint-specific function
of the state in hundreds of gradient steps (benchmarks/probe_joint_function.py).

``--teacher-command-slew`` labels every state with what the teacher does when it is fed the
command that the tracking reward follows (``--reward-command-slew R``: the command rate-limited
to R per second per component) while the student sees the raw command, as at deployment. The
student is taught the teacher behind a rate limiter, i.e. a gradual change of gait after a step
in the command. Why: the default ``pretrained`` student falls in 30 of 2,048 evaluation episodes
on raw step commands, every one within 4 s of a change, and in none behind ``urma eval
--command-slew 2`` (docs/results, sessions 20 and 22). Measured with the default's recipe
(docs/results, session 26): 59 falls of 2,048 against the default's 30, go1's teacher falling
behind the rate limit as often as without it; the default recipe does not use it.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
import optax

from ..errors import UrmaError
from ..evaluate.evaluation import with_command
from ..evaluate.policy import Policy
from ..evaluate.runs import RunInfo, resolve_run
from ..rate_limit import slew_toward
from ..registry import load_robot
from ..yamlio import write_yaml
from .config import TrainConfig
from .ppo import TrainState, learning_rate_at
from .trainer import Trainer, rollout_rows

LOG_STD_COEF = 0.1
DISTILL_EPOCHS = 4       # regression steps per iteration: 4 x 4 minibatches of 1,024 (cpu preset batch)
DISTILL_MINIBATCHES = 4
DISTILL_FILE = "distill.yaml"


class Teacher(NamedTuple):
    robot: str
    run: str              # the teacher run folder (as given)
    policy: Any           # evaluate.policy.Policy bound to [robot]
    log_std: np.ndarray   # [J_robot] the teacher's state-independent log-std


def teacher_run(spec: str | Path) -> RunInfo:
    """The run ``--teacher`` names: a run folder (its newest checkpoint), or one checkpoint of a
    run, ``RUN/checkpoints/ckpt_<N>.json`` (or ``.msgpack``), to distil an earlier point of it."""
    path = Path(spec)
    if path.suffix in (".json", ".msgpack") and path.parent.name == "checkpoints":
        return resolve_run(path.parent.parent, checkpoint=str(path))
    if path.is_file():
        raise UrmaError("a --teacher is a run folder or a checkpoint in its checkpoints/ folder "
                        "(ckpt_<N>.json)", path=path)
    return resolve_run(spec)


def load_teachers(runs: list[str | Path]) -> dict[str, Teacher]:
    """``{robot: Teacher}``: each run (a folder or one of its checkpoints, :func:`teacher_run`) must
    have been trained on exactly one robot, one run per robot."""
    teachers: dict[str, Teacher] = {}
    for spec in runs:
        info = teacher_run(spec)
        if len(info.robots) != 1:
            raise UrmaError(f"a teacher is a single-robot run; this one was trained on {', '.join(info.robots)}",
                            path=info.path)
        robot = info.robots[0]
        if robot in teachers:
            raise UrmaError(f"two teachers for {robot}: {teachers[robot].run} and {spec}")
        policy = Policy(info)
        r = load_robot(robot)
        policy.bind([robot], len(r.joints), len(r.feet))
        actor = policy.actor_params
        if "log_std" not in actor or np.ndim(actor["log_std"]) != 1:
            raise UrmaError(f"the teacher's architecture '{policy.arch}' has no state-independent log-std "
                            "(use a --arch single run)", path=info.path)
        teachers[robot] = Teacher(robot, str(spec), policy, np.asarray(actor["log_std"])[: len(r.joints)])
    if not teachers:
        raise UrmaError("give at least one --teacher run")
    return teachers


class DistillTrainer(Trainer):
    """The PPO trainer's run folder, env, network, logs and checkpoints; ``iterate`` distils."""

    def __init__(self, cfg: TrainConfig, run_dir: Path, teachers: dict[str, Teacher], steps: int,
                 teacher_decay: float = 0.5, epochs: int = DISTILL_EPOCHS, minibatches: int = DISTILL_MINIBATCHES,
                 teacher_command_slew: bool = False):
        """``cfg`` is the run's configuration for the PPO that continues it (config.yaml);
        ``steps`` (per robot), ``teacher_decay`` (fraction of them) and ``epochs`` x
        ``minibatches`` regression steps per iteration are the distillation's own;
        ``teacher_command_slew``: the teachers see the rate-limited command (module docs)."""
        if cfg.arch != "urma":
            raise UrmaError("the distillation student is URMA (--arch urma)")
        if teacher_command_slew and not cfg.reward_command_slew > 0:
            raise UrmaError("--teacher-command-slew feeds the teachers the command the tracking reward follows: "
                            "it needs --reward-command-slew R > 0")
        self.teachers = teachers
        self.distill_steps = int(steps)
        self.teacher_decay = float(teacher_decay)
        self.teacher_command_slew = bool(teacher_command_slew)
        super().__init__(cfg, run_dir)
        self.distill_update = make_distill_update_fn(self.net, self.optimizer, cfg.ppo, int(epochs), int(minibatches))
        write_yaml(self.run_dir / DISTILL_FILE, {
            "method": "DAgger: student URMA regresses its teachers' mean actions on the states it visits",
            "teachers": {t.robot: t.run for t in teachers.values()}, "steps": self.distill_steps,
            "teacher_decay": self.teacher_decay,
            "teacher_command": (f"rate-limited to {cfg.reward_command_slew:g} per s (the tracking reward's)"
                                if self.teacher_command_slew else "raw (the student's)"),
            "epochs": int(epochs), "minibatches": int(minibatches), "log_std_coef": LOG_STD_COEF,
            "continue_with": f"urma train --resume --run-dir {self.run_dir} --steps N  (PPO)"})
        self._rows = {name: np.flatnonzero(self.robot_index == i) for i, name in enumerate(self.robot_names)}
        self._teacher_log_std = np.zeros((self.env.num_envs, self.j_max), np.float32)
        for name, rows in self._rows.items():
            ls = teachers[name].log_std
            self._teacher_log_std[np.ix_(rows, np.arange(len(ls)))] = ls

    @property
    def budget(self) -> int:
        return self.distill_steps

    def save(self):
        """Every checkpoint carries fresh Adam moments (and a fresh warm-up count) for the PPO that
        continues it: the distillation's were estimated on the regression loss, whose gradients
        are far smaller once the student imitates well, and the first PPO step divided by them
        moved the Go2 policy by approx KL 0.65 (the KL control then cut the lr to 0.06x)."""
        kept = self.state
        self.state = TrainState(kept.params, self.optimizer.init(kept.params))
        try:
            return super().save()
        finally:
            self.state = kept

    @property
    def beta(self) -> float:
        """Probability that an environment acts with its teacher in this iteration."""
        horizon = self.teacher_decay * self.distill_steps
        return max(0.0, 1.0 - self.steps_per_robot / horizon) if horizon > 0 else 0.0

    def teacher_observation(self, obs):
        """What the teachers see: ``obs`` itself, or with ``teacher_command_slew`` its command
        replaced by the one this step's tracking reward follows (the env's rate-limited copy,
        which a new episode starts at its command, one more step toward the current command)."""
        if not self.teacher_command_slew:
            return obs
        step = self.cfg.reward_command_slew * self.env.dt
        return with_command(obs, slew_toward(np, np.asarray(self.env.tracked_command),
                                             np.asarray(self.env.command), step))

    def teacher_means(self, obs) -> np.ndarray:
        """Each row's teacher mean action [B, J_max] (0 on padding)."""
        out = np.zeros((self.env.num_envs, self.j_max), np.float32)
        for name, rows in self._rows.items():
            t = self.teachers[name]
            j, f = t.policy._bound["j"], t.policy._bound["f"]
            sub = jax.tree_util.tree_map(lambda x, rows=rows: np.asarray(x)[rows], obs)
            sub = sub._replace(joint_obs=sub.joint_obs[:, :j], joint_desc=sub.joint_desc[:, :j],
                               joint_mask=sub.joint_mask[:, :j], foot_obs=sub.foot_obs[:, :f],
                               foot_desc=sub.foot_desc[:, :f], foot_mask=sub.foot_mask[:, :f],
                               robot_id=np.zeros(len(rows), np.int32))
            out[rows, :j] = t.policy(sub)
        return out

    def iterate(self) -> dict[str, Any]:
        import time

        labels: list[np.ndarray] = []
        teacher_rows = self.np_rng.random(self.env.num_envs) < self.beta
        student_act = self.act

        def act(params, obs, key, *rest):  # the rollout's policy: teacher or student per env, labels recorded
            a, logp, v = student_act(params, obs, key, *rest)
            mu = self.teacher_means(self.teacher_observation(obs))
            labels.append(mu)
            if teacher_rows.any():
                noise = np.asarray(jax.random.normal(jax.random.fold_in(key, 1), mu.shape))
                a_t = np.where(np.asarray(obs.joint_mask), mu + np.exp(self._teacher_log_std) * noise, 0.0)
                a = np.where(teacher_rows[:, None], a_t.astype(np.float32), np.asarray(a))
            return a, logp, v

        t0 = time.perf_counter()
        self.act = act
        try:
            batch, roll = self.collect()
        finally:
            self.act = student_act
        t1 = time.perf_counter()
        T = self.cfg.rollout_steps
        # in the row order of Trainer.collect's batch
        target = jnp.asarray(rollout_rows(np.stack(labels)))
        per_step = np.broadcast_to(self._teacher_log_std, (T,) + self._teacher_log_std.shape)
        target_log_std = jnp.asarray(rollout_rows(per_step))
        lr = learning_rate_at(self.cfg.ppo, self.steps_per_robot, self.cfg.steps)
        self.key, k = jax.random.split(self.key)
        state, m = self.distill_update(self.state, batch, target, target_log_std, lr, k)
        m = {name: float(v) for name, v in jax.device_get(m).items()}
        t2 = self._keep_update(state, m, batch, t0)
        m["lr_scale"] = self.lr_scale
        return self._row(m, roll, t1 - t0, t2 - t1)


@functools.lru_cache(maxsize=4)
def make_distill_update_fn(net, optimizer, ppo_cfg, epochs: int, minibatches: int):
    """Jitted ``update(state, batch, target_mean, target_log_std, lr, key) -> (state, metrics)``:
    ``epochs`` x ``minibatches`` regression steps (module doc) with the PPO optimiser."""
    def loss_fn(params, mb, target, target_log_std, tables):
        obs, desc_index = mb._replace(joint_desc_table=tables[0], foot_desc_table=tables[1]).network_inputs()
        mean, log_std, value, _ = net.apply(params, obs, desc_index)
        mask = obs.joint_mask
        n_real = jnp.maximum(mask.sum(), 1)
        imitation = jnp.sum(jnp.where(mask, (mean - target) ** 2, 0.0)) / n_real
        std_loss = jnp.sum(jnp.where(mask, (log_std - target_log_std) ** 2, 0.0)) / n_real
        v_loss = 0.5 * jnp.mean((value - mb.returns) ** 2)
        loss = imitation + ppo_cfg.value_coef * v_loss + LOG_STD_COEF * std_loss
        return loss, {"loss": loss, "policy_loss": imitation, "value_loss": v_loss,
                      "action_std": jnp.sum(jnp.where(mask, jnp.exp(log_std), 0.0)) / n_real}

    grad_fn = jax.value_and_grad(loss_fn, has_aux=True)

    @jax.jit
    def update(state, batch, target, target_log_std, lr, key):
        n = target.shape[0]
        mb_size = n // minibatches
        opt_state = state.opt_state
        opt_state.hyperparams["learning_rate"] = jnp.asarray(lr, jnp.float32)
        state = TrainState(state.params, opt_state)
        tables = (batch.joint_desc_table, batch.foot_desc_table)
        samples = (batch._replace(joint_desc_table=None, foot_desc_table=None), target, target_log_std)

        def minibatch_step(st, idx):
            mb, tgt, tls = jax.tree_util.tree_map(lambda x: jnp.take(x, idx, axis=0), samples)
            (_, stats), grads = grad_fn(st.params, mb, tgt, tls, tables)
            updates, new_opt = optimizer.update(grads, st.opt_state, st.params)
            stats["grad_norm"] = optax.tree.norm(grads)
            return TrainState(optax.apply_updates(st.params, updates), new_opt), stats

        def epoch_step(st, k):
            perm = jax.random.permutation(k, n)[: mb_size * minibatches]
            return jax.lax.scan(minibatch_step, st, perm.reshape(minibatches, mb_size))

        state, stats = jax.lax.scan(epoch_step, state, jax.random.split(key, epochs))
        metrics = jax.tree_util.tree_map(jnp.mean, stats)
        var_r = jnp.var(batch.returns)
        metrics["explained_variance"] = jnp.where(var_r > 0, 1.0 - jnp.var(batch.returns - batch.values) / var_r,
                                                  jnp.nan)
        metrics["learning_rate"] = jnp.asarray(lr, jnp.float32)
        return state, metrics

    return update
