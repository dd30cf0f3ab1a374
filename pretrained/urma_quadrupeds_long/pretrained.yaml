name: urma_quadrupeds_long
source_run: /tmp/s18/p2/quads4
checkpoint: ckpt_00000434.json
robots: [unitree_a1, unitree_go1, unitree_go2, anymal_c]
arch: urma
preset: cpu
steps_per_robot: 1777664
global_step: 7110656
iteration: 434
wall_time_s: 3873.7
wall_time_h: 1.08
saved_at: '2026-12-21T09:08:30'
command: 'urma distill --teacher docs/results/teachers/unitree_a1_mlp_8.0M --teacher docs/results/teachers/unitree_go1_mlp_7.3M
  --teacher docs/results/teachers/unitree_go2_mlp_7.4M --teacher docs/results/teachers/anymal_c_mlp_7.4M
  --steps 400000 --randomize-after 20000000 --no-reward-clip (21 min), then urma train --resume --run-dir
  RUN (PPO, 44 min, stopped at 1.78M steps/robot); one command: TEACHER_ROOT=docs/results/teachers NO_REWARD_CLIP=1
  scripts/quadrupeds4_pipeline.sh OUT 70. The teachers: single-robot MLPs of 7.3-8.0M steps (docs/results/teachers)'
files: [config.yaml, checkpoints/ckpt_00000434.json, checkpoints/ckpt_00000434.msgpack, metrics.csv, curves.png]
shipped_at: '2026-12-21T09:13:51'
urma_version: 0.1.0
