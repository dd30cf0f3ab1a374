name: urma_quadrupeds
source_run: /tmp/exp4/runs/quads4_more
checkpoint: ckpt_00000176.json
robots: [unitree_a1, unitree_go1, unitree_go2, anymal_c]
arch: urma
preset: cpu
steps_per_robot: 720896
global_step: 2883584
iteration: 176
wall_time_s: 1418.0
wall_time_h: 0.39
saved_at: '2026-12-15T07:14:25'
command: 'urma train --robots X --arch single (one teacher per robot: unitree_a1, unitree_go1 1.80M steps;
  anymal_c 1.0M; unitree_go2 1.76M); urma distill --teacher T_a1 --teacher T_go1 --teacher T_go2 --teacher
  T_anymal_c --steps 250000; urma train --resume --run-dir RUN (PPO, 463k steps/robot)'
files: [config.yaml, checkpoints/ckpt_00000176.json, checkpoints/ckpt_00000176.msgpack, metrics.csv, curves.png]
shipped_at: '2026-12-15T07:15:18'
urma_version: 0.1.0
