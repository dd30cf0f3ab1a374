name: unitree_a1_mlp_8.0M
source_run: /tmp/s18/t/a1
checkpoint: ckpt_00001945.json
robots: [unitree_a1]
arch: single
preset: cpu
steps_per_robot: 7966720
global_step: 7966720
iteration: 1945
wall_time_s: 4849.9
wall_time_h: 1.35
saved_at: '2026-12-21T08:02:02'
command: urma train --robots unitree_a1 --arch single --preset cpu --max-iterations 440 (session 16's
  pipeline teacher, 1.80M); urma train --resume --run-dir RUN --randomize-after 20000000 (session 18,
  stopped at 7.97M)
files: [config.yaml, checkpoints/ckpt_00001945.json, checkpoints/ckpt_00001945.msgpack, metrics.csv, curves.png]
shipped_at: '2026-12-21T08:05:52'
urma_version: 0.1.0
