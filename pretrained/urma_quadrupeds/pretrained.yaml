name: urma_quadrupeds
source_run: /tmp/exp8/ship/quads4
checkpoint: ckpt_00000904.json
robots: [unitree_a1, unitree_go1, unitree_go2, anymal_c]
arch: urma
preset: cpu
steps_per_robot: 3702784
global_step: 14811136
iteration: 904
wall_time_s: 5069.0
wall_time_h: 1.41
saved_at: '2026-12-15T13:33:34'
command: 'scripts/quadrupeds4_pipeline.sh OUT 120: urma train --arch single per robot (440 iterations,
  1.8M steps each), urma distill --teacher x4 --steps 400000 --randomize-after 20000000, urma train --resume
  --run-dir RUN until the 2-hour budget; this checkpoint: 3.70M steps/robot, 118 min into the pipeline
  (session 6''s run resumed at 2.94M without randomisation)'
files: [config.yaml, checkpoints/ckpt_00000904.json, checkpoints/ckpt_00000904.msgpack, metrics.csv, curves.png]
shipped_at: '2026-12-15T17:23:04'
urma_version: 0.1.0
