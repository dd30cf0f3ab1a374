"""Data parallelism of the MJX trainer: a tiny training on two CPU devices equals the
single-device one up to floating-point tolerance.

Runs in a subprocess with ``XLA_FLAGS=--xla_force_host_platform_device_count=2`` (the flag must
be set before JAX starts, and must not leak into the other tests). In that process the same
training (unitree_a1, the ``single`` MLP policy to keep the compile short, every randomisation on, 2 envs, 2 iterations of 4 steps, one PPO
gradient step per iteration) runs once on a 1-device mesh and once on a 2-device mesh with
the environments sharded over both; parameters, metrics and the environment state are
compared.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from urma_cli.registry import robot_names

SCRIPT = r"""
import json, sys, tempfile
import numpy as np
import jax
from urma_cli.learn.config import preset_config, with_overrides
from urma_cli.learn.distributed import make_mesh
from urma_cli.learn.jax_trainer import MjxTrainer
from urma_cli.env.mjx_backend import MjxConfig

assert len(jax.devices()) == 2, jax.devices()
cfg = with_overrides(preset_config("cpu", ["unitree_a1"], "single"), envs_per_robot=2, rollout_steps=4,
                     epochs=1, minibatches=1, steps=16, seed=3)
import dataclasses
if hasattr(cfg.ppo, "warmup_updates"):  # full-size Adam steps, so that training visibly moves the weights
    cfg = dataclasses.replace(cfg, ppo=dataclasses.replace(cfg.ppo, warmup_updates=0))
out = {}
for ndev in (1, 2):
    with tempfile.TemporaryDirectory() as d:
        tr = MjxTrainer(cfg, d + "/run", mesh=make_mesh(ndev), mjx_cfg=MjxConfig(bank_size=16))
        p0 = jax.device_get(tr.state.params)
        rows = [tr.iterate() for _ in range(2)]
        leaf = tr.env_state.robots[0].data.qpos
        out[ndev] = dict(params=jax.device_get(tr.state.params), p0=p0, rows=rows,
                         qpos=np.asarray(jax.device_get(leaf)),
                         obs=np.asarray(jax.device_get(tr.env_state.obs.joint_obs)),
                         devices=len(leaf.sharding.device_set))
        tr.tb.close()
fl = lambda t: np.concatenate([np.ravel(x) for x in jax.tree_util.tree_leaves(t)])
a, b = fl(out[1]["params"]), fl(out[2]["params"])
res = {
    "devices": [out[1]["devices"], out[2]["devices"]],
    "param_diff": float(np.abs(a - b).max()),
    "param_change": float(np.abs(a - fl(out[1]["p0"])).max()),
    "qpos_diff": float(np.abs(out[1]["qpos"] - out[2]["qpos"]).max()),
    "obs_diff": float(np.abs(out[1]["obs"] - out[2]["obs"]).max()),
    "loss": [[r["loss"] for r in out[n]["rows"]] for n in (1, 2)],
    "value_loss": [[r["value_loss"] for r in out[n]["rows"]] for n in (1, 2)],
}
print("RESULT " + json.dumps(res))
"""


def test_two_devices_match_one_device(tmp_path: Path):
    if "unitree_a1" not in robot_names():
        pytest.skip("robot 'unitree_a1' is not in the registry")
    env = dict(os.environ)
    env["XLA_FLAGS"] = (env.get("XLA_FLAGS", "") + " --xla_force_host_platform_device_count=2").strip()
    env["JAX_PLATFORMS"] = "cpu"
    proc = subprocess.run([sys.executable, "-c", SCRIPT], env=env, cwd=tmp_path, capture_output=True, text=True,
                          timeout=900)
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("RESULT ")]
    assert proc.returncode == 0 and lines, proc.stdout[-3000:] + proc.stderr[-3000:]
    res = json.loads(lines[-1][len("RESULT "):])
    print(res)
    assert res["devices"] == [1, 2], res  # the 2-device run really shards the environments
    assert res["param_change"] > 1e-4, res  # training moved the parameters
    # ... identically on 1 and 2 devices, up to float32 rounding of the sharded reductions that
    # Adam's normalised steps carry into the weights (measured 1.2e-5 of a 6e-4 change)
    assert res["param_diff"] < 0.05 * res["param_change"], res
    # the physics of each environment is the same program on 1 or 2 devices, but XLA fuses the
    # differently shaped shards differently; float32 rounding then grows through the contact
    # solver over the 8 steps (measured ~8e-5), hence 1e-3 (the CPU/MJX parity scale)
    assert res["qpos_diff"] < 1e-3, res
    assert res["obs_diff"] < 1e-3, res
    for x, y in zip(res["loss"][0] + res["value_loss"][0], res["loss"][1] + res["value_loss"][1]):
        assert abs(x - y) <= 1e-4 * max(1.0, abs(x)), res
