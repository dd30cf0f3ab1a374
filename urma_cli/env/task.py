"""The task math of the locomotion environment as pure functions over arrays.

Every function takes the array module ``xp`` (``numpy`` or ``jax.numpy``) first and uses only
operations both provide (no in-place writes, no Python loops over environments), so the CPU
env (cpu_env.py) and the MJX env (mjx_env.py) share exactly this code. Random numbers are never
drawn here: callers pass uniform samples in, which keeps the functions deterministic and
jit-friendly.

A policy step is composed here once for both backends: :func:`actions_to_targets` (actions ->
PD targets, before the physics) and :func:`step_outcome` (after the physics: rewards,
terminations, unstable masking, truncation, episode bookkeeping); :func:`observe` assembles the
observation. Their inputs are small typed structs of ``[B, ...]`` arrays: :class:`TaskStatic`
(per-robot constants, padded), :class:`SampledParams` (the randomised values the step reads),
:class:`PhysicsResult` (what the physics produced) and :class:`TaskState` (what the task carries
from step to step).

Shapes: ``B`` environments, ``J`` joints (padded to J_max), ``F`` feet (padded to F_max),
``P`` left/right foot pairs. Quaternions are MuJoCo's (w, x, y, z). Velocities of the trunk are
in the trunk frame (MuJoCo's free-joint angular velocity already is; the linear one is rotated).

Choices where SPEC is silent (documented here, used by the env):

Observation scaling (SPEC §2 "normalised to about [-1, 1]"), see :data:`OBS_SCALES`:
  joint   q - q_nominal raw (rad), qdot x 0.1, a_{t-1} x 0.1 (actions are clipped to +-10)
  foot    contact flag {0, 1}, time since last contact in s clipped to [0, 1]
  general trunk angular velocity x 0.25, command raw (already in [-1, 1]), unit gravity vector
          in the trunk frame raw, the 7 general description values (descriptors.general_vector)
  critic  trunk linear velocity raw (m/s, the command range), the 16 actor values, trunk height
          as h / h_nominal - 1
Missing (dropped) observations are set to :data:`urma_cli.env.config.MISSING` (0).

Rewards (paper table 2, SPEC §6): every term below returns its *signed* value (tracking terms
positive, penalties negative); :func:`combine_rewards` multiplies by the robot's coefficient,
the curriculum factor (penalties T3-T14 only) and dt, sums and clips at 0 (EnvConfig.reward_clip
and EnvConfig.fall_penalty are opt-in departures: no clip, a cost on the step that falls).
  T7  counts joints outside the central 90 % of their (sampled) range (midpoint +- 0.45 range).
  T8  joint acceleration is the finite difference (qdot_t - qdot_{t-1}) / dt over a policy step.
  T9  torque is the actuator force, mean of tau^2 over the physics substeps.
  T12 counts the robot's bodies whose non-foot collision geoms touch the floor during the policy
      step (the trunk included; as the reference implementation counts collision groups).
  T13 as the authors' code computes it (the code behind the paper's numbers, SPEC §6):
      sum_f contact_f (t_f - 0.5), where t_f is the time since the foot's last contact
      *after* this step's update (0 for a foot in contact), times the positive coefficient
      0.1. So a foot on the ground costs 0.5 coef per step and a foot in the air nothing:
      the term pays for stepping and against standing. The paper's table prints a minus sign
      the code does not have. Two readings tried before (session notes, docs/results): the
      paper's sign with 1(p_f) = "in contact" paid +0.5 per stance foot (a bonus for standing,
      measured: Go2 stood and never walked); legged_gym's touchdown bonus,
      -sum_f touchdown_f (t_air - 0.5), let the single-robot MLP walk but paid nothing
      against URMA's kneeling stance.
  T14 -sum over left/right pairs (robot.yaml symmetry_pairs) of both-feet-in-the-air.
"""

from __future__ import annotations

from typing import Any, NamedTuple

from urma_cli.rate_limit import slew_toward
from urma_cli.registry import REWARD_TERMS

TRACKING_TERMS = REWARD_TERMS[:2]
PENALTY_TERMS = REWARD_TERMS[2:]
TRACKING_SIGMA = 0.25
SOFT_LIMIT = 0.9
AIR_TIME_TARGET = 0.5
AIR_TIME_OBS_CLIP = 1.0
ACTION_CLIP = 10.0   # actions are clipped to +-ACTION_CLIP (NaN -> 0) before they reach the PD targets

OBS_SCALES = {
    "joint_pos": 1.0,
    "joint_vel": 0.1,
    "last_action": 0.1,
    "ang_vel": 0.25,
    "lin_vel": 1.0,
    "command": 1.0,
    "gravity": 1.0,
}


# --------------------------------------------------------------------------- geometry

def _cross(xp, a, b):
    ax, ay, az = a[..., 0], a[..., 1], a[..., 2]
    bx, by, bz = b[..., 0], b[..., 1], b[..., 2]
    return xp.stack([ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx], axis=-1)


def quat_rotate_inverse(xp, quat, v):
    """Rotate world vectors ``v`` [..., 3] into the frame of ``quat`` [..., 4] (w, x, y, z)."""
    w = quat[..., :1]
    u = quat[..., 1:4]
    t = 2.0 * _cross(xp, u, v)
    return v - w * t + _cross(xp, u, t)


def projected_gravity(xp, quat):
    """Unit gravity direction (0, 0, -1) in the trunk frame [..., 3] (third row of R^T, negated)."""
    w, x, y, z = quat[..., 0], quat[..., 1], quat[..., 2], quat[..., 3]
    return xp.stack([-2.0 * (x * z - w * y), -2.0 * (y * z + w * x), -(1.0 - 2.0 * (x * x + y * y))], axis=-1)


def roll_pitch(xp, quat):
    """Roll and pitch [..., 2] of a (w, x, y, z) quaternion (R = Rz(yaw) Ry(pitch) Rx(roll))."""
    w, x, y, z = quat[..., 0], quat[..., 1], quat[..., 2], quat[..., 3]
    roll = xp.arctan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    pitch = xp.arcsin(xp.clip(2.0 * (w * y - z * x), -1.0, 1.0))
    return xp.stack([roll, pitch], axis=-1)


def quat_from_euler(xp, roll, pitch, yaw):
    """(w, x, y, z) quaternions [..., 4] from roll/pitch/yaw (rotation R = Rz(yaw) Ry(pitch) Rx(roll))."""
    cr, sr = xp.cos(roll * 0.5), xp.sin(roll * 0.5)
    cp, sp = xp.cos(pitch * 0.5), xp.sin(pitch * 0.5)
    cy, sy = xp.cos(yaw * 0.5), xp.sin(yaw * 0.5)
    return xp.stack([
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ], axis=-1)


# --------------------------------------------------------------------------- commands, feet

def resample_commands(xp, command, u_resample, u_new, prob):
    """New command U[-1, 1]^3 where ``u_resample`` [B] < prob; ``u_new`` [B, 3] uniform [0, 1)."""
    new = 2.0 * u_new - 1.0
    return xp.where((u_resample < prob)[:, None], new, command)


def update_air_time(xp, contact, air_time, dt):
    """Time since last contact per foot after this step, and the air time before it.

    ``air_time`` [B, F] is the time since the last contact at the previous step; a foot in
    contact now gets 0, a foot in the air gets air_time + dt. Returns (new_air_time, previous).
    """
    new = xp.where(contact, 0.0, air_time + dt)
    return new, air_time


# --------------------------------------------------------------------------- observations

def joint_observation(xp, q, qd, q_nominal, last_action, joint_mask):
    """[B, J, 3] = [q - q_nominal, qdot * 0.1, a_{t-1} * 0.1], 0 on padding joints."""
    obs = xp.stack([
        (q - q_nominal) * OBS_SCALES["joint_pos"],
        qd * OBS_SCALES["joint_vel"],
        last_action * OBS_SCALES["last_action"],
    ], axis=-1)
    return xp.where(joint_mask[..., None], obs, 0.0)


def foot_observation(xp, contact, air_time, foot_mask):
    """[B, F, 2] = [contact flag, time since last contact clipped to 1 s], 0 on padding/masked."""
    obs = xp.stack([contact.astype(air_time.dtype), xp.clip(air_time, 0.0, AIR_TIME_OBS_CLIP)], axis=-1)
    return xp.where(foot_mask[..., None], obs, 0.0)


def general_observation(xp, ang_vel, command, gravity, general_vector):
    """Actor general observation [B, 16]: ang_vel(3), command(3), gravity(3), general(7)."""
    return xp.concatenate([
        ang_vel * OBS_SCALES["ang_vel"],
        command * OBS_SCALES["command"],
        gravity * OBS_SCALES["gravity"],
        general_vector,
    ], axis=-1)


def critic_observation(xp, lin_vel, general, height, nominal_height):
    """Critic general observation [B, 20]: lin_vel(3), the 16 actor values, h / h_nominal - 1."""
    h = height / xp.maximum(nominal_height, 1e-3) - 1.0
    return xp.concatenate([lin_vel * OBS_SCALES["lin_vel"], general, h[:, None]], axis=-1)


def add_uniform_noise(xp, value, u, scale):
    """value + scale * U[-1, 1] from uniform samples ``u`` in [0, 1) of the same shape."""
    return value + scale * (2.0 * u - 1.0)


def dropout(xp, obs, u, prob, missing=0.0):
    """Set whole entity observations [B, N, k] to ``missing`` where ``u`` [B, N] < prob."""
    return xp.where((u < prob)[..., None], missing, obs)


# --------------------------------------------------------------------------- rewards

def reward_terms(
    xp,
    *,
    lin_vel,          # [B, 3] trunk frame
    ang_vel,          # [B, 3] trunk frame
    command,          # [B, 3] (vx, vy, yaw rate)
    rp,               # [B, 2] roll, pitch
    q, q_nominal,     # [B, J]
    range_lo, range_hi,  # [B, J]
    qd, qd_prev,      # [B, J]
    tau_sq,           # [B, J] mean squared actuator force over the substeps
    action, last_action,  # [B, J]
    joint_mask,       # [B, J] bool
    height, nominal_height,  # [B]
    n_collisions,     # [B]
    contact,          # [B, F] bool, foot touching the floor this step
    air_time_prev,    # [B, F] time in the air before this step
    foot_mask,        # [B, F] bool (real feet, regardless of foot_observations)
    pair_left, pair_right,  # [B, P] int foot indices
    pair_mask,        # [B, P] bool
    dt,
) -> dict[str, Any]:
    """Signed values of T1..T14 (paper table 2) per environment, keyed by REWARD_TERMS names."""
    m = joint_mask.astype(q.dtype)
    fm = foot_mask.astype(q.dtype)
    cf = contact.astype(q.dtype) * fm
    air_time_now, _ = update_air_time(xp, contact, air_time_prev, dt)  # updated first, as in the reference
    xy_err = xp.sum((lin_vel[:, :2] - command[:, :2]) ** 2, axis=-1)
    yaw_err = (ang_vel[:, 2] - command[:, 2]) ** 2
    mid = 0.5 * (range_lo + range_hi)
    half = 0.5 * SOFT_LIMIT * (range_hi - range_lo)
    outside = ((q < mid - half) | (q > mid + half)).astype(q.dtype) * m
    qdd = (qd - qd_prev) / dt
    P = pair_left.shape[1]
    no_lr = 1.0 - xp.take_along_axis(cf, xp.concatenate([pair_left, pair_right], axis=1), axis=1)
    no_left, no_right = no_lr[:, :P], no_lr[:, P:]
    return {
        "xy_velocity": xp.exp(-xy_err / TRACKING_SIGMA),
        "yaw_rate": xp.exp(-yaw_err / TRACKING_SIGMA),
        "z_velocity": -lin_vel[:, 2] ** 2,
        "ang_vel_rp": -xp.sum(ang_vel[:, :2] ** 2, axis=-1),
        "orientation": -xp.sum(rp ** 2, axis=-1),
        "nominal_pose": -xp.sum(((q - q_nominal) ** 2) * m, axis=-1),
        "joint_limits": -xp.sum(outside, axis=-1),
        "joint_acc": -xp.sum((qdd ** 2) * m, axis=-1),
        "torque": -xp.sum(tau_sq * m, axis=-1),
        "action_rate": -xp.sum(((action - last_action) ** 2) * m, axis=-1),
        "height": -(height - nominal_height) ** 2,
        "collisions": -n_collisions.astype(q.dtype),
        "air_time": xp.sum(cf * (air_time_now - AIR_TIME_TARGET), axis=-1),
        "symmetry": -xp.sum(no_left * no_right * pair_mask.astype(q.dtype), axis=-1),
    }


def curriculum_factor(xp, global_step, curriculum_steps):
    """min(t / T, 1) per environment (T <= 0 means no ramp)."""
    T = xp.asarray(curriculum_steps, dtype=float)
    t = xp.asarray(global_step, dtype=float)
    return xp.where(T > 0, xp.minimum(t / xp.maximum(T, 1.0), 1.0), 1.0)


def combine_rewards(xp, terms, coefficients, curriculum, dt, clip: bool = True):
    """Weighted terms and their total, clipped at 0 from below (SPEC §6) unless ``clip`` is False.

    ``coefficients`` [B, 14] in REWARD_TERMS order, ``curriculum`` [B] (applied to T3..T14).
    Returns (reward [B] = max(sum_i coef_i * c_i * dt * term_i, 0), weighted [B, 14] in
    REWARD_TERMS order).
    """
    stacked = xp.stack([terms[name] for name in REWARD_TERMS], axis=-1)
    penalty = xp.asarray([name not in TRACKING_TERMS for name in REWARD_TERMS])
    ramp = xp.where(penalty, xp.asarray(curriculum)[..., None] * xp.ones_like(stacked), 1.0)
    weighted = coefficients * ramp * dt * stacked
    total = xp.sum(weighted, axis=-1)
    return (xp.maximum(total, 0.0) if clip else total), weighted


def tracking_errors(xp, lin_vel, ang_vel, command):
    """|v_xy - c_xy| and |w_z - c_yaw| per environment (for logging)."""
    xy = xp.sqrt(xp.sum((lin_vel[:, :2] - command[:, :2]) ** 2, axis=-1))
    yaw = xp.abs(ang_vel[:, 2] - command[:, 2])
    return xy, yaw


# --------------------------------------------------------------------------- terminations

def terminations(xp, *, height_kind, trunk_contact, height, min_height):
    """Trunk-contact robots end when the trunk touches the floor; height robots when the trunk
    is below ``min_height``. ``height_kind`` [B] bool selects the rule per environment."""
    return xp.where(height_kind, height < min_height, trunk_contact)


def truncations(xp, episode_step, episode_steps):
    return episode_step >= episode_steps


def curriculum(xp, enabled: bool, global_step, curriculum_steps):
    """The penalty factor per environment: :func:`curriculum_factor`, or 1 when the curriculum is off."""
    if not enabled:
        return xp.ones(curriculum_steps.shape[0])
    return curriculum_factor(xp, global_step, curriculum_steps)


# --------------------------------------------------------------------------- one policy step

class TaskStatic(NamedTuple):
    """Per-robot constants repeated over each robot's rows, padded to J_max / F_max / P_max."""

    joint_mask: Any         # [B, J] bool, real joints
    foot_real: Any          # [B, F] bool, feet that exist (rewards)
    foot_mask: Any          # [B, F] bool, feet that are observed
    pair_left: Any          # [B, P] int foot indices of the left/right pairs (T14)
    pair_right: Any         # [B, P]
    pair_mask: Any          # [B, P] bool
    coefficients: Any       # [B, 14] REWARD_TERMS order
    curriculum_steps: Any   # [B] ramp length T (rewards.yaml x EnvConfig.curriculum_scale)
    nominal_height: Any     # [B]
    height_kind: Any        # [B] bool, height termination (else trunk contact)
    min_height: Any         # [B]


class SampledParams(NamedTuple):
    """The randomised per-environment values a step reads ([B, J] padded, or [B])."""

    q_nominal: Any          # [B, J] seen nominal pose
    sigma_a: Any            # [B] seen action scale
    joint_offset: Any       # [B, J] unseen offset of the PD target
    range_lo: Any           # [B, J] sampled joint range
    range_hi: Any           # [B, J]
    delay: Any              # [B] bool, hold the previous action for one step


class PhysicsResult(NamedTuple):
    """What a backend's physics produced for one policy step (unstable rows already reset to
    their nominal state, joint velocities already clipped to the sampled limits)."""

    q: Any                  # [B, J]
    qd: Any                 # [B, J]
    qd_prev: Any            # [B, J] joint velocities before the step
    trunk_pos: Any          # [B, 3] world
    trunk_quat: Any         # [B, 4] (w, x, y, z)
    lin_vel_world: Any      # [B, 3]
    ang_vel: Any            # [B, 3] trunk frame
    contact: Any            # [B, F] bool, foot touched the floor during the step
    trunk_contact: Any      # [B] bool
    n_collisions: Any       # [B] bodies whose non-foot geoms touched the floor
    tau_sq: Any             # [B, J] mean squared actuator force over the substeps
    unstable: Any           # [B] bool


class TaskState(NamedTuple):
    """What the task carries from one policy step to the next."""

    command: Any            # [B, 3]
    last_action: Any        # [B, J]
    air_time: Any           # [B, F] time since the last contact
    episode_step: Any       # [B] int
    episode_return: Any     # [B]
    tracked_command: Any    # [B, 3] the command the tracking reward followed at the last step


class StepOutcome(NamedTuple):
    """The task's verdict on one policy step (before any automatic reset)."""

    reward: Any             # [B] (0 for unstable rows)
    weighted: Any           # [B, 14] weighted terms in REWARD_TERMS order (0 for unstable rows)
    terminated: Any         # [B] bool (unstable rows included)
    truncated: Any          # [B] bool
    done: Any               # [B] bool
    xy_error: Any           # [B]
    yaw_error: Any          # [B]
    contact: Any            # [B, F] bool, real feet of stable rows
    air_time: Any           # [B, F] after this step
    episode_step: Any       # [B] steps of the episode including this one
    episode_return: Any     # [B] return of the episode including this step
    curriculum: Any         # [B] penalty factor used
    tracked_command: Any    # [B, 3] the command the tracking terms T1, T2 were scored against


def actions_to_targets(xp, actions, joint_mask, params: SampledParams, last_action):
    """Policy actions [B, J] -> (the action the task records, the PD position target).

    NaN -> 0, +-inf and everything else clipped to +-ACTION_CLIP, padding joints 0; a delayed
    row applies its previous action; target = q_nominal + sigma_a * applied + joint_offset."""
    a = xp.clip(xp.nan_to_num(actions, nan=0.0, posinf=ACTION_CLIP, neginf=-ACTION_CLIP), -ACTION_CLIP, ACTION_CLIP)
    a = xp.where(joint_mask, a, 0.0)
    applied = xp.where(params.delay[:, None], last_action, a)
    target = params.q_nominal + params.sigma_a[:, None] * applied + params.joint_offset
    return a, target


def step_outcome(xp, static: TaskStatic, params: SampledParams, phys: PhysicsResult, prev: TaskState,
                 action, curriculum, dt: float, episode_steps: int, reward_clip: bool = True,
                 fall_penalty: float = 0.0, reward_command_slew: float = 0.0) -> StepOutcome:
    """Rewards, terminations and truncations of one policy step (paper table 2, SPEC §6).

    Unstable rows count as terminated with reward 0 and zero weighted terms and errors; their
    contacts, torques and previous velocities are ignored. ``action`` is the recorded action of
    :func:`actions_to_targets`, ``curriculum`` [B] the penalty factor (:func:`curriculum`).
    ``reward_clip`` False leaves the total unclipped; ``fall_penalty`` is subtracted from the
    reward of a step that ends in a fall (a termination, not an unstable reset), after the
    clip (EnvConfig; both off in the paper). ``reward_command_slew`` R > 0 scores the tracking
    terms T1, T2 against a rate-limited copy of the command, which follows it at most R per
    second per component from ``prev.tracked_command`` (a new episode starts it at its command);
    the observation keeps the raw command and ``xy_error``/``yaw_error`` are measured against it
    (EnvConfig.reward_command_slew; 0, the paper: the raw command)."""
    bad = phys.unstable
    contact = phys.contact & ~bad[:, None] & static.foot_real
    qd_prev = xp.where(bad[:, None], 0.0, phys.qd_prev)
    tau_sq = xp.where(bad[:, None], 0.0, phys.tau_sq)
    n_col = xp.where(bad, 0.0, phys.n_collisions)
    lin_vel = quat_rotate_inverse(xp, phys.trunk_quat, phys.lin_vel_world)
    height = phys.trunk_pos[:, 2]
    new_air, air_prev = update_air_time(xp, contact, prev.air_time, dt)
    tracked = (slew_toward(xp, prev.tracked_command, prev.command, reward_command_slew * dt)
               if reward_command_slew > 0 else prev.command)
    terms = reward_terms(
        xp, lin_vel=lin_vel, ang_vel=phys.ang_vel, command=tracked, rp=roll_pitch(xp, phys.trunk_quat),
        q=phys.q, q_nominal=params.q_nominal, range_lo=params.range_lo, range_hi=params.range_hi,
        qd=phys.qd, qd_prev=qd_prev, tau_sq=tau_sq, action=action, last_action=prev.last_action,
        joint_mask=static.joint_mask, height=height, nominal_height=static.nominal_height,
        n_collisions=n_col, contact=contact, air_time_prev=air_prev, foot_mask=static.foot_real,
        pair_left=static.pair_left, pair_right=static.pair_right, pair_mask=static.pair_mask, dt=dt)
    reward, weighted = combine_rewards(xp, terms, static.coefficients, curriculum, dt, clip=reward_clip)
    xy_err, yaw_err = tracking_errors(xp, lin_vel, phys.ang_vel, prev.command)
    fell = terminations(xp, height_kind=static.height_kind, trunk_contact=phys.trunk_contact & ~bad,
                        height=height, min_height=static.min_height)
    if fall_penalty:
        reward = xp.where(fell, reward - fall_penalty, reward)
    terminated = fell | bad
    reward = xp.where(bad, 0.0, reward)
    episode_step = prev.episode_step + 1
    truncated = truncations(xp, episode_step, episode_steps) & ~terminated
    return StepOutcome(
        reward=reward, weighted=xp.where(bad[:, None], 0.0, weighted), terminated=terminated,
        truncated=truncated, done=terminated | truncated, xy_error=xp.where(bad, 0.0, xy_err),
        yaw_error=xp.where(bad, 0.0, yaw_err), contact=contact, air_time=new_air, episode_step=episode_step,
        episode_return=prev.episode_return + reward, curriculum=curriculum, tracked_command=tracked)


# --------------------------------------------------------------------------- one observation

class ObservationInputs(NamedTuple):
    """The state an observation is made of ([B, ...] padded)."""

    q: Any                  # [B, J]
    qd: Any                 # [B, J]
    trunk_pos: Any          # [B, 3]
    trunk_quat: Any         # [B, 4]
    lin_vel_world: Any      # [B, 3]
    ang_vel: Any            # [B, 3]
    command: Any            # [B, 3]
    last_action: Any        # [B, J]
    contact: Any            # [B, F] bool
    air_time: Any           # [B, F]
    q_nominal: Any          # [B, J] seen nominal pose
    general_vector: Any     # [B, 7] descriptors.general_vector


class ObservationNoise(NamedTuple):
    """Uniform samples in [0, 1) and per-row scales of the observation noise."""

    u: Any                  # [B, 2 J + 6]: q (J), qdot (J), angular velocity (3), gravity (3)
    scale: Any              # [B, 4] q, qdot, angular velocity, gravity


class ObservationDropout(NamedTuple):
    """Uniform samples in [0, 1) and per-row probabilities of dropping an entity's observation."""

    u_joint: Any            # [B, J]
    u_foot: Any             # [B, F]
    p_joint: Any            # [B, 1]
    p_foot: Any             # [B, 1]


def observe(xp, s: ObservationInputs, static: TaskStatic, noise: ObservationNoise | None,
            dropout_: ObservationDropout | None, missing: float):
    """(joint_obs [B, J, 3], foot_obs [B, F, 2], general [B, 16], critic_general [B, 20]) with the
    noise added and entities dropped (to ``missing``) where given; not yet cast or made finite."""
    q, qd, ang = s.q, s.qd, s.ang_vel
    grav = projected_gravity(xp, s.trunk_quat)
    lin = quat_rotate_inverse(xp, s.trunk_quat, s.lin_vel_world)
    if noise is not None:
        J, u, sc = q.shape[1], noise.u, noise.scale
        q = add_uniform_noise(xp, q, u[:, :J], sc[:, :1])
        qd = add_uniform_noise(xp, qd, u[:, J:2 * J], sc[:, 1:2])
        ang = add_uniform_noise(xp, ang, u[:, 2 * J:2 * J + 3], sc[:, 2:3])
        grav = add_uniform_noise(xp, grav, u[:, 2 * J + 3:], sc[:, 3:4])
    joint_obs = joint_observation(xp, q, qd, s.q_nominal, s.last_action, static.joint_mask)
    foot_obs = foot_observation(xp, s.contact, s.air_time, static.foot_mask)
    if dropout_ is not None:
        joint_obs = dropout(xp, joint_obs, dropout_.u_joint, dropout_.p_joint, missing)
        foot_obs = dropout(xp, foot_obs, dropout_.u_foot, dropout_.p_foot, missing)
    general = general_observation(xp, ang, s.command, grav, s.general_vector)
    critic = critic_observation(xp, lin, general, s.trunk_pos[:, 2], static.nominal_height)
    return joint_obs, foot_obs, general, critic
