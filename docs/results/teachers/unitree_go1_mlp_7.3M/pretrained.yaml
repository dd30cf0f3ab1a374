name: unitree_go1_mlp_7.3M
source_run: /tmp/s18/t/go1
checkpoint: ckpt_00001791.json
robots: [unitree_go1]
arch: single
preset: cpu
steps_per_robot: 7335936
global_step: 7335936
iteration: 1791
wall_time_s: 4769.9
wall_time_h: 1.32
saved_at: '2026-12-21T08:02:03'
command: urma train --robots unitree_go1 --arch single --preset cpu --max-iterations 440 (session 16's
  pipeline teacher, 1.80M); urma train --resume --run-dir RUN --randomize-after 20000000 (session 18,
  stopped at 7.34M)
files: [config.yaml, checkpoints/ckpt_00001791.json, checkpoints/ckpt_00001791.msgpack, metrics.csv, curves.png]
shipped_at: '2026-12-21T08:05:55'
urma_version: 0.1.0
