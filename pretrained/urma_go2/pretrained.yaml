name: urma_go2
source_run: /tmp/exp4/runs/go2_distill_ppo
checkpoint: ckpt_00000254.json
robots: [unitree_go2]
arch: urma
preset: cpu
steps_per_robot: 1040384
global_step: 1040384
iteration: 254
wall_time_s: 1519.0
wall_time_h: 0.42
saved_at: '2026-12-15T05:42:14'
command: urma train --robots unitree_go2 --arch single (teacher, 1.76M steps); urma distill --teacher
  T --steps 1000000 (stopped at 569k); urma train --resume --run-dir RUN (PPO, stopped at 1.04M in total)
files: [config.yaml, checkpoints/ckpt_00000254.json, checkpoints/ckpt_00000254.msgpack, metrics.csv, curves.png]
shipped_at: '2026-12-15T06:43:13'
urma_version: 0.1.0
