"""How close does a policy drive each robot's joints to their torque and velocity limits?
Per robot and joint kind (the joints' order in robot.yaml, taken in groups of three: hip,
thigh, calf on the quadrupeds), the 99th percentile of |tau| / torque limit (the largest
actuator force over a policy step's physics substeps) and of |qdot| / velocity limit, and the
share of policy steps at 95 % of either limit (docs/results, session 26).

    python scripts/torque_margins.py --from pretrained --robots unitree_a1,unitree_go1 --episodes 16 --seed 1

It runs `urma eval`'s episodes (its evaluation loop through ``evaluate(on_step=...)``: the same
command schedules, mean actions, no randomisation) on the CPU backend and reads the actuator
force sensors of every substep. Steps after an episode's first end are left out.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from urma_cli.errors import UrmaError
from urma_cli.evaluate import evaluation
from urma_cli.evaluate.policy import Policy
from urma_cli.evaluate.runs import resolve_run
from urma_cli.registry import resolve_robot_set

KINDS = 3  # joints per leg on the quadrupeds; other robots are reported in groups of three too


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--from", dest="run", default="pretrained")
    ap.add_argument("--robots", default="unitree_a1,unitree_go1,unitree_go2,anymal_c")
    ap.add_argument("--episodes", type=int, default=16)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--seconds", type=float, default=20.0, help="episode length cap")
    ap.add_argument("--threads", type=int, default=1)
    args = ap.parse_args(argv)
    try:
        robots = resolve_robot_set(args.robots)
        policy = Policy(resolve_run(args.run))
    except UrmaError as exc:
        print(f"torque_margins: error: {exc}", file=sys.stderr)
        return 2
    cfg = evaluation.EvalConfig(episodes=args.episodes, seconds=args.seconds, seed=args.seed, threads=args.threads,
                                backend="cpu")
    made = {}
    make_env = evaluation.make_env

    def keep_env(robots_, cfg_):  # the evaluation's env, to read its actuator sensors each step
        made["env"] = make_env(robots_, cfg_)
        return made["env"]

    tau_rows, qd_rows, alive = [], [], []

    def on_step(t, res, active):
        env = made["env"]
        tau = np.zeros((env.num_envs, env.J_max))
        for s in env.slots:
            sens = s.phys.out_sens[:, :, s.phys.sensors.actuator]  # [n, substeps, J]
            tau[s.rows, :s.J] = np.abs(sens).max(axis=1)
        tau_rows.append(tau)
        qd_rows.append(np.abs(env.qd))
        alive.append(active)

    evaluation.make_env = keep_env
    try:
        results = evaluation.evaluate(policy, robots, cfg, on_step=on_step)
    finally:
        evaluation.make_env = make_env
    env = made["env"]
    torque_limit, velocity_limit = np.ones((env.num_envs, env.J_max)), np.ones((env.num_envs, env.J_max))
    for s in env.slots:  # each robot's rows, with its nominal limits (the env's robot table)
        torque_limit[s.rows, :s.J] = s.table.nominal.torque_limit
        velocity_limit[s.rows, :s.J] = s.table.nominal.velocity_limit
    tau = np.stack(tau_rows) / torque_limit      # [T, B, J]
    qd = np.stack(qd_rows) / velocity_limit
    live = np.stack(alive)                       # [T, B]
    print(f"{args.run}: {args.episodes} episodes per robot, seed {args.seed}; |tau| / torque limit and "
          "|qdot| / velocity limit over the policy steps")
    for r_i, (robot, res) in enumerate(zip(robots, results)):
        rows = np.asarray(env.robot_index) == r_i
        J = len(robot.joints)
        t_r, v_r = tau[:, rows, :J][live[:, rows]], qd[:, rows, :J][live[:, rows]]  # [steps, J]
        print(f"{robot.name}: {int(res.falls.sum())} falls, {len(t_r)} steps")
        for k in range(min(KINDS, J)):
            cols = list(range(k, J, KINDS))
            t, v = t_r[:, cols], v_r[:, cols]
            name = robot.joints[k]
            print(f"  joints like {name:16s} tau p99 {np.percentile(t, 99):.2f}, >= 95 %: {np.mean(t >= 0.95):.4f}"
                  f"   qdot p99 {np.percentile(v, 99):.2f}, >= 95 %: {np.mean(v >= 0.95):.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
