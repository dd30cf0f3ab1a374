name: unitree_go2_mlp_7.4M
source_run: /tmp/s17/ship_go2
checkpoint: ckpt_00001804.json
robots: [unitree_go2]
arch: single
preset: cpu
steps_per_robot: 7389184
global_step: 7389184
iteration: 1804
wall_time_s: 3793.6
wall_time_h: 1.05
saved_at: '2026-12-21T04:46:06'
command: urma train --robots unitree_go2 --arch single --preset cpu --max-iterations 440 (scripts/quadrupeds4_pipeline.sh,
  session 16), then urma train --resume on a copy with randomize_after 20000000 in config.yaml (session
  17)
files: [config.yaml, checkpoints/ckpt_00001804.json, checkpoints/ckpt_00001804.msgpack, metrics.csv, curves.png]
shipped_at: '2026-12-21T06:11:40'
urma_version: 0.1.0
