name: urma_quadrupeds
source_run: /tmp/exp4/runs/quads4_distill_ppo
checkpoint: ckpt_00000102.json
robots: [unitree_a1, unitree_go1, unitree_go2, anymal_c]
arch: urma
preset: cpu
steps_per_robot: 417792
global_step: 1671168
iteration: 102
wall_time_s: 971.9
wall_time_h: 0.27
saved_at: '2026-12-15T06:36:00'
command: 'urma train --robots X --arch single (one teacher per robot: unitree_a1, unitree_go1 1.80M steps;
  anymal_c 1.0M; unitree_go2 1.76M); urma distill --teacher T_a1 --teacher T_go1 --teacher T_go2 --teacher
  T_anymal_c --steps 250000; urma train --resume --run-dir RUN (PPO, 164k steps/robot)'
files: [config.yaml, checkpoints/ckpt_00000102.json, checkpoints/ckpt_00000102.msgpack, metrics.csv, curves.png]
shipped_at: '2026-12-15T06:43:13'
urma_version: 0.1.0
