name: urma_quadrupeds
source_run: /tmp/exp5/runs/quads_cont
checkpoint: ckpt_00000692.json
robots: [unitree_a1, unitree_go1, unitree_go2, anymal_c]
arch: urma
preset: cpu
steps_per_robot: 2834432
global_step: 11337728
iteration: 692
wall_time_s: 7313.5
wall_time_h: 2.03
saved_at: '2026-12-15T09:22:16'
command: 'urma train --robots X --arch single (one teacher per robot: unitree_a1, unitree_go1 1.80M steps;
  anymal_c 1.0M; unitree_go2 1.76M); urma distill --teacher T_a1 --teacher T_go1 --teacher T_go2 --teacher
  T_anymal_c --steps 250000; urma train --resume --run-dir RUN (PPO to 2.83M steps/robot in total)'
files: [config.yaml, checkpoints/ckpt_00000692.json, checkpoints/ckpt_00000692.msgpack, metrics.csv, curves.png]
shipped_at: '2026-12-15T09:25:33'
urma_version: 0.1.0
