"""``urma export``: a URMA actor's deterministic action for one robot as an ONNX graph, plus a
deployment manifest (YAML) beside it.

The graph is written op by op with the ``onnx.helper`` API from the Flax parameters (no
tracing): MatMul/Add (Dense), LayerNormalization (epsilon 1e-6 like Flax), Elu, Tanh,
Softmax, Transpose+MatMul (the attention sum of eq. 2), Concat, Unsqueeze/Squeeze, Clip.
Opset 17 (the first with LayerNormalization). The learnable temperatures are folded into a
constant ``1 / (exp(log_tau) + 0.015)``.

Inputs (float32, ``batch`` is dynamic, J/F the robot's joints/feet in ``manifest.joints`` /
``manifest.feet`` order):

``joint_obs [batch, J, 3]``   [q - q_nominal, qdot * 0.1, previous action * 0.1]
``joint_desc [batch, J, 23]`` normalised joint descriptions (values in the manifest)
``foot_obs [batch, F, 2]``    [contact flag, time since last contact (s, clipped at 1)]
``foot_desc [batch, F, 10]``  normalised foot descriptions (values in the manifest)
``general [batch, 16]``       angular velocity * 0.25 (trunk frame), command (vx, vy, yaw rate),
                              gravity in the trunk frame, the robot's general vector (7)
``lin_vel [batch, 3]``        only for runs trained with ``--actor-lin-vel``: the trunk's linear
                              velocity in the trunk frame (m/s), a state estimate on a robot

The foot inputs are absent for robots without foot observations (e.g. silver_badger): their
foot latent is zero, as in training (all-false foot mask).

Outputs: ``action [batch, J]`` (the policy mean, clipped ±10) and ``joint_target [batch, J]``
= ``q_nominal + sigma_a * action`` (the PD position target, rad).

Only ``--arch urma`` runs are exported; the baselines are not (they are comparisons in
simulation, not deployment targets).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import jax
import numpy as np

import descriptors

from ..env import MISSING, EnvConfig, MultiRobotEnv
from ..env.task import AIR_TIME_OBS_CLIP, OBS_SCALES
from ..env.types import (
    FOOT_DESC_DIM,
    FOOT_OBS_DIM,
    GENERAL_DIM,
    JOINT_DESC_DIM,
    JOINT_OBS_DIM,
    critic_columns,
    general_columns,
)
from ..errors import UrmaError
from ..yamlio import write_yaml
from .command_rate import check_command_slew

OPSET = 17
IR_VERSION = 8
LN_EPS = 1e-6
MIN_TEMPERATURE = 0.015
DESC_DIMS = {"joint": descriptors.JOINT_DIM, "foot": descriptors.FOOT_DIM}  # values per description vector
GENERAL_LAYOUT = [
    "ang_vel_x", "ang_vel_y", "ang_vel_z", "command_vx", "command_vy", "command_yaw_rate",
    "gravity_x", "gravity_y", "gravity_z", "kp", "kd", "sigma_a", "mass", "length", "width", "height",
]
assert len(GENERAL_LAYOUT) == GENERAL_DIM


class _Graph:
    def __init__(self):
        from onnx import helper, numpy_helper

        self.helper, self.numpy_helper = helper, numpy_helper
        self.nodes: list = []
        self.inits: list = []
        self._n = 0

    def name(self, hint: str) -> str:
        self._n += 1
        return f"{hint}_{self._n}"

    def const(self, arr, hint: str = "c") -> str:
        arr = np.asarray(arr)
        if arr.dtype.kind == "f":
            arr = arr.astype(np.float32)
        n = self.name(hint)
        self.inits.append(self.numpy_helper.from_array(arr, n))
        return n

    def op(self, op_type: str, inputs: list[str], hint: str | None = None, **attrs) -> str:
        out = self.name(hint or op_type.lower())
        self.nodes.append(self.helper.make_node(op_type, inputs, [out], name=out, **attrs))
        return out

    # layers
    def dense(self, x: str, p: dict, hint: str) -> str:
        y = self.op("MatMul", [x, self.const(p["kernel"], f"{hint}_W")], f"{hint}_mm")
        return self.op("Add", [y, self.const(p["bias"], f"{hint}_b")], hint)

    def layer_norm(self, x: str, p: dict, hint: str) -> str:
        return self.op("LayerNormalization",
                       [x, self.const(p["scale"], f"{hint}_g"), self.const(p["bias"], f"{hint}_b")],
                       hint, axis=-1, epsilon=LN_EPS)

    def elu(self, x: str) -> str:
        return self.op("Elu", [x], alpha=1.0)

    def contrast(self, desc: str, hint: str) -> str:
        """``networks.contrast_descriptions`` for one robot (every row real): [d, (d - mean) / (std + 0.1)]."""
        mean = self.op("ReduceMean", [desc], f"{hint}_mean", axes=[1], keepdims=1)  # opset 17: axes attribute
        c = self.op("Sub", [desc, mean], f"{hint}_centred")
        std = self.op("Sqrt", [self.op("ReduceMean", [self.op("Mul", [c, c])], axes=[1], keepdims=1)])
        scaled = self.op("Div", [c, self.op("Add", [std, self.const(np.float32(0.1))])], f"{hint}_contrast")
        return self.op("Concat", [desc, scaled], f"{hint}_desc_in_x", axis=-1)


def _np_tree(tree):
    return jax.tree_util.tree_map(lambda a: np.asarray(a, dtype=np.float32), tree)


def _contrasted(p: dict, dim: int) -> bool:
    """Whether a description Dense was trained with ``--desc-contrast`` (it reads 2 x dim values)."""
    return p["kernel"].shape[0] == 2 * dim


def _encoder(g: _Graph, p: dict, obs: str, desc: str, latent: int, emb_dim: int, hint: str, layer_norm: bool):
    if _contrasted(p["desc_in"], DESC_DIMS[hint]):
        desc = g.contrast(desc, hint)
    h = g.dense(desc, p["desc_in"], f"{hint}_desc_in")
    if layer_norm:
        h = g.layer_norm(h, p["desc_ln"], f"{hint}_desc_ln")
    h = g.op("Tanh", [g.dense(g.elu(h), p["desc_out"], f"{hint}_desc_out")])
    inv_tau = 1.0 / (float(np.exp(p["log_temperature"])) + MIN_TEMPERATURE)
    attn = g.op("Softmax", [g.op("Mul", [h, g.const(np.float32(inv_tau), f"{hint}_inv_tau")])], f"{hint}_attn", axis=-1)
    emb = g.elu(g.dense(obs, p["obs_embed"], f"{hint}_obs_embed"))
    z = g.op("MatMul", [g.op("Transpose", [attn], perm=[0, 2, 1]), emb])  # [b, L, E]
    z = g.op("Reshape", [z, g.const(np.array([-1, latent * emb_dim], np.int64))], f"{hint}_z")
    return z, emb


def build_urma_graph(actor: dict, J: int, F: int, feet_observed: bool, nominal: np.ndarray, sigma_a: float,
                     layer_norm: bool = True, latent_j: int = 64, latent_f: int = 32, emb_dim: int = 4,
                     doc: str = "", lin_vel: bool = False):
    """ONNX ModelProto of the URMA actor (SPEC §4) for one robot with J joints and F feet;
    ``lin_vel``: the actor of an ``--actor-lin-vel`` run (an extra ``lin_vel`` input)."""
    import onnx
    from onnx import TensorProto, helper

    p = _np_tree(actor)
    g = _Graph()
    inputs = [helper.make_tensor_value_info("joint_obs", TensorProto.FLOAT, ["batch", J, JOINT_OBS_DIM]),
              helper.make_tensor_value_info("joint_desc", TensorProto.FLOAT, ["batch", J, JOINT_DESC_DIM])]
    zj, emb_j = _encoder(g, p["joint_encoder"], "joint_obs", "joint_desc", latent_j, emb_dim, "joint", layer_norm)
    if feet_observed and F > 0:
        inputs += [helper.make_tensor_value_info("foot_obs", TensorProto.FLOAT, ["batch", F, FOOT_OBS_DIM]),
                   helper.make_tensor_value_info("foot_desc", TensorProto.FLOAT, ["batch", F, FOOT_DESC_DIM])]
        zf, _ = _encoder(g, p["foot_encoder"], "foot_obs", "foot_desc", latent_f, emb_dim, "foot", layer_norm)
    else:  # all-false foot mask: the foot latent is zero (batch-sized through a zero MatMul)
        zf = g.op("MatMul", ["general", g.const(np.zeros((GENERAL_DIM, latent_f * emb_dim), np.float32), "zero_feet")],
                  "foot_z")
    inputs.append(helper.make_tensor_value_info("general", TensorProto.FLOAT, ["batch", GENERAL_DIM]))
    if lin_vel:  # networks.actor_general: [general, trunk linear velocity]
        inputs.append(helper.make_tensor_value_info("lin_vel", TensorProto.FLOAT, ["batch", 3]))
    x = g.op("Concat", ["general"] + (["lin_vel"] if lin_vel else []) + [zj, zf], "core_in", axis=1)
    x = g.dense(x, p["core_0"], "core_0")
    if layer_norm:
        x = g.layer_norm(x, p["core_ln"], "core_ln")
    x = g.dense(g.elu(x), p["core_1"], "core_1")
    x = g.dense(g.elu(x), p["core_2"], "core_2")  # [b, 128], linear
    dec_in = g.contrast("joint_desc", "dec") if _contrasted(p["dec_desc_in"], DESC_DIMS["joint"]) else "joint_desc"
    d = g.dense(dec_in, p["dec_desc_in"], "dec_desc_in")
    if layer_norm:
        d = g.layer_norm(d, p["dec_desc_ln"], "dec_desc_ln")
    d = g.dense(g.elu(d), p["dec_desc_out"], "dec_desc_out")  # [b, J, 128]
    W, b = p["mean_in"]["kernel"], p["mean_in"]["bias"]
    nc, ne = p["core_2"]["kernel"].shape[1], emb_dim  # mean_in input = [core latent, f_psi(o_j), g_omega(d_j)]
    core_part = g.op("Unsqueeze", [g.op("MatMul", [x, g.const(W[:nc], "mean_in_Wcore")]),
                                   g.const(np.array([1], np.int64))])  # [b, 1, 128]
    emb_part = g.op("MatMul", [emb_j, g.const(W[nc:nc + ne], "mean_in_Wemb")])
    dec_part = g.op("MatMul", [d, g.const(W[nc + ne:], "mean_in_Wdec")])
    h = g.op("Add", [g.op("Add", [g.op("Add", [dec_part, emb_part]), core_part]), g.const(b, "mean_in_b")], "mean_in")
    if layer_norm:
        h = g.layer_norm(h, p["mean_ln"], "mean_ln")
    m = g.dense(g.elu(h), p["mean_out"], "mean_out")  # [b, J, 1]
    m = g.op("Squeeze", [m, g.const(np.array([-1], np.int64))])
    if "readout" in p:  # the --readout variant: + <x / rms(x), W_r g_j + b_r> / C (networks.URMAActor)
        ms = g.op("ReduceMean", [g.op("Mul", [x, x])], "x_ms", axes=[-1], keepdims=1)  # opset 17
        x_hat = g.op("Div", [x, g.op("Sqrt", [g.op("Add", [ms, g.const(np.float32(1e-6))])])], "x_hat")
        r = g.dense(d, p["readout"], "readout")  # [b, J, C]
        xr = g.op("MatMul", [r, g.op("Unsqueeze", [x_hat, g.const(np.array([-1], np.int64))])])  # [b, J, 1]
        xr = g.op("Squeeze", [xr, g.const(np.array([-1], np.int64))])
        m = g.op("Add", [m, g.op("Mul", [xr, g.const(np.float32(1.0 / nc), "inv_c")])], "mean_readout")
        off = g.op("Squeeze", [g.dense(d, p["offset"], "offset"), g.const(np.array([-1], np.int64))])
        m = g.op("Add", [m, off], "mean_offset")
    g.nodes.append(helper.make_node("Clip", [m, g.const(np.float32(-10.0)), g.const(np.float32(10.0))], ["action"],
                                    name="action"))
    g.nodes.append(helper.make_node(
        "Add", [g.const(np.asarray(nominal, np.float32), "q_nominal"),
                g.op("Mul", ["action", g.const(np.float32(sigma_a), "sigma_a")])],
        ["joint_target"], name="joint_target"))
    outputs = [helper.make_tensor_value_info("action", TensorProto.FLOAT, ["batch", J]),
               helper.make_tensor_value_info("joint_target", TensorProto.FLOAT, ["batch", J])]
    graph = helper.make_graph(g.nodes, "urma_actor", inputs, outputs, initializer=g.inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", OPSET)], producer_name="urma",
                              doc_string=doc)
    model.ir_version = IR_VERSION
    onnx.checker.check_model(model)
    return model


def robot_descriptions(robot) -> dict[str, np.ndarray]:
    """The descriptions and general vector the network sees for ``robot`` (nominal values,
    randomisation off), straight from the environment so they are exactly the training ones."""
    env = MultiRobotEnv([robot], EnvConfig.evaluation(envs_per_robot=1, threads=1), seed=0)
    try:
        obs = env.reset()
        J, F = len(robot.joints), len(robot.feet)
        return {"joint_desc": np.asarray(obs.joint_desc[0, :J]), "foot_desc": np.asarray(obs.foot_desc[0, :F]),
                "general_vector": np.asarray(obs.general[0, general_columns("general_vector")]),
                "feet_observed": bool(obs.foot_mask[0, :F].any())}
    finally:
        env.close()


def sample_inputs(robot, steps: int = 30, seed: int = 0, lin_vel: bool = False) -> tuple[Any, dict[str, np.ndarray]]:
    """A batch of real observations of ``robot`` (random actions from a randomised env), as an
    ``Observation`` and as the ONNX input dictionary."""
    env = MultiRobotEnv([robot], EnvConfig(envs_per_robot=4, threads=1), seed=seed)
    rng = np.random.default_rng(seed)
    try:
        obs = env.reset()
        for _ in range(steps):
            obs = env.step(rng.normal(0, 0.5, (env.num_envs, env.J_max)).astype(np.float32)).obs
    finally:
        env.close()
    return obs, onnx_inputs(obs, len(robot.joints), len(robot.feet), bool(np.asarray(obs.foot_mask)[:, :].any()),
                            lin_vel)


def onnx_inputs(obs, J: int, F: int, feet_observed: bool, lin_vel: bool = False) -> dict[str, np.ndarray]:
    feed = {"joint_obs": np.asarray(obs.joint_obs[:, :J], np.float32),
            "joint_desc": np.asarray(obs.joint_desc[:, :J], np.float32),
            "general": np.asarray(obs.general, np.float32)}
    if lin_vel:
        feed["lin_vel"] = np.asarray(obs.critic_general[:, critic_columns("lin_vel")], np.float32)
    if feet_observed and F > 0:
        feed["foot_obs"] = np.asarray(obs.foot_obs[:, :F], np.float32)
        feed["foot_desc"] = np.asarray(obs.foot_desc[:, :F], np.float32)
    return feed


def command_section(slew: float) -> dict[str, Any]:
    """The manifest's ``command``: how the operator's velocity command reaches ``general``'s
    command columns (step changes, or rate-limited by ``slew`` per second per component)."""
    if slew > 0:
        note = (f"rate-limit the operator's command before the policy: each control step it moves at most "
                f"{slew:g} / rate_hz toward the target, per component (m/s, m/s, rad/s); `urma eval "
                f"--command-slew {slew:g}` scores the policy fed this way")
    else:
        note = "the operator's command as it is (step changes, as in training and `urma eval`)"
    return {"slew_per_s": float(slew), "note": note}


def manifest(robot, policy, onnx_path: Path, desc: dict, verification: dict | None,
             command_slew: float = 0.0) -> dict[str, Any]:
    import descriptors

    ctl = robot.control
    dj = {j.name: j for j in robot.description.joints}
    J, F = len(robot.joints), len(robot.feet)
    inputs = [
        {"name": "joint_obs", "shape": ["batch", J, JOINT_OBS_DIM],
         "content": "per joint [q - q_nominal, qdot, previous action]"},
        {"name": "joint_desc", "shape": ["batch", J, JOINT_DESC_DIM], "content": "descriptions.joint_desc (constant)"},
    ]
    if desc["feet_observed"] and F:
        inputs += [{"name": "foot_obs", "shape": ["batch", F, FOOT_OBS_DIM],
                    "content": "per foot [contact, time since last contact]"},
                   {"name": "foot_desc", "shape": ["batch", F, FOOT_DESC_DIM],
                    "content": "descriptions.foot_desc (constant)"}]
    inputs.append({"name": "general", "shape": ["batch", GENERAL_DIM], "content": "observation.general.layout"})
    if policy.net.cfg.actor_lin_vel:
        inputs.append({"name": "lin_vel", "shape": ["batch", 3],
                       "content": "trunk linear velocity (vx, vy, vz) in the trunk frame, m/s (a state estimate)"})
    return {
        "robot": robot.name,
        "display_name": robot.display_name,
        "morphology": robot.morphology,
        "policy": {"onnx": onnx_path.name, "opset": OPSET, "run": str(policy.run.path),
                   "checkpoint": policy.run.checkpoint.name, "arch": policy.arch,
                   "steps_per_robot": policy.steps_per_robot, "trained_on": policy.train_robots,
                   "inputs": inputs,
                   "outputs": [{"name": "action", "shape": ["batch", J], "content": "policy mean, clipped to +-10"},
                               {"name": "joint_target", "shape": ["batch", J],
                                "content": "q_nominal + sigma_a * action (rad), the PD position target"}]},
        "control": {
            "rate_hz": 50, "physics_timestep": 0.005,
            "law": ("tau = kp * (q_target - q) - kd * qdot, clipped to +-torque_limit; "
                    "q_target = q_nominal + sigma_a * action"),
            "kp": float(ctl.kp), "kd": float(ctl.kd), "sigma_a": float(ctl.sigma_a),
        },
        "command": command_section(command_slew),
        "joints": [{"name": n, "nominal": float(robot.nominal_qpos[i]),
                    "range": [float(v) for v in dj[n].range] if n in dj else None,
                    "torque_limit": float(dj[n].torque_limit) if n in dj else None,
                    "velocity_limit": float(dj[n].velocity_limit) if n in dj else None}
                   for i, n in enumerate(robot.joints)],
        "feet": [f.name for f in robot.feet],
        "foot_observations": desc["feet_observed"],
        "observation": {
            "missing_value": float(MISSING),
            "missing_note": "a joint or foot whose observation is unavailable gets this value in all its columns",
            "joint_obs": {"columns": ["q - q_nominal (rad)", "qdot (rad/s)", "previous action"],
                          "scales": [OBS_SCALES["joint_pos"], OBS_SCALES["joint_vel"], OBS_SCALES["last_action"]]},
            "foot_obs": {"columns": ["contact flag (0/1)", "time since last contact (s)"],
                         "scales": [1.0, 1.0], "clip": [None, AIR_TIME_OBS_CLIP]},
            "general": {"layout": GENERAL_LAYOUT,
                        "scales": [OBS_SCALES["ang_vel"]] * 3 + [OBS_SCALES["command"]] * 3
                        + [OBS_SCALES["gravity"]] * 3 + [1.0] * descriptors.GENERAL_DIM,
                        "frames": "angular velocity and gravity (unit vector) in the trunk frame; command in "
                                  f"m/s, m/s, rad/s; the last {descriptors.GENERAL_DIM} values are constant "
                                  "(descriptions.general_vector)"},
        },
        "descriptions": {
            "joint_layout": [[n, k] for n, k in descriptors.JOINT_COLUMNS],
            "foot_layout": [[n, k] for n, k in descriptors.FOOT_COLUMNS],
            "joint_desc": desc["joint_desc"].astype(float).round(7).tolist(),
            "foot_desc": desc["foot_desc"].astype(float).round(7).tolist(),
            "general_vector": desc["general_vector"].astype(float).round(7).tolist(),
        },
        "verification": verification or {},
    }


def export_policy(policy, robot, out: Path, verify: bool = True, command_slew: float = 0.0) -> dict[str, Any]:
    """Write ``out`` (.onnx) and ``out`` with suffix ``.yaml`` (the manifest, its ``command``
    section recording ``command_slew``). Returns a report."""
    import onnx

    check_command_slew(command_slew)
    if policy.arch != "urma":
        raise UrmaError(f"export writes URMA actors only; the run {policy.run.label} is a '{policy.arch}' baseline")
    out = Path(out)
    if out.suffix.lower() != ".onnx":
        raise UrmaError("the output file must end in .onnx", path=out)
    J, F = len(robot.joints), len(robot.feet)
    desc = robot_descriptions(robot)
    ln = bool(policy.cfg.layer_norm)
    doc = f"URMA actor of {policy.run.path} ({policy.run.checkpoint.name}) for {robot.name}; see the manifest YAML."
    model = build_urma_graph(policy.actor_params, J, F, desc["feet_observed"], robot.nominal_qpos,
                             float(robot.control.sigma_a), layer_norm=ln, doc=doc,
                             lin_vel=policy.net.cfg.actor_lin_vel)
    out.parent.mkdir(parents=True, exist_ok=True)
    onnx.save(model, str(out))
    verification = None
    if verify:
        verification = verify_export(policy, robot, out)
    man_path = out.with_suffix(".yaml")
    write_yaml(man_path, manifest(robot, policy, out, desc, verification, command_slew))
    return {"onnx": out, "manifest": man_path, "verification": verification, "joints": J, "feet": F,
            "feet_observed": desc["feet_observed"]}


def verify_export(policy, robot, onnx_path: Path) -> dict[str, Any]:
    """Max |ONNX - JAX| of the action on real observations of the robot (onnxruntime)."""
    try:
        import onnxruntime as ort
    except ImportError:
        return {"checked": False, "reason": "onnxruntime is not installed (pip install 'urma[export]')"}
    obs, feed = sample_inputs(robot, lin_vel=policy.net.cfg.actor_lin_vel)
    policy.bind([robot.name], obs.joint_obs.shape[1], obs.foot_obs.shape[1])
    ref = policy(obs)[:, :len(robot.joints)]
    sess = ort.InferenceSession(str(onnx_path), providers=["CPUExecutionProvider"])
    got = sess.run(["action"], feed)[0]
    return {"checked": True, "samples": int(ref.shape[0]), "max_abs_error": float(np.abs(got - ref).max()),
            "onnxruntime": ort.__version__}
