name: anymal_c_mlp_7.4M
source_run: /tmp/s18/t/anymal
checkpoint: ckpt_00001800.json
robots: [anymal_c]
arch: single
preset: cpu
steps_per_robot: 7372800
global_step: 7372800
iteration: 1800
wall_time_s: 3798.9
wall_time_h: 1.06
saved_at: '2026-12-21T07:22:35'
command: urma train --robots anymal_c --arch single --preset cpu --max-iterations 440 (session 16's pipeline
  teacher, 1.80M); urma train --resume --run-dir RUN with randomize_after 20M (sessions 17-18, to iteration
  1800 = 7.37M)
files: [config.yaml, checkpoints/ckpt_00001800.json, checkpoints/ckpt_00001800.msgpack, metrics.csv, curves.png]
shipped_at: '2026-12-21T08:05:58'
urma_version: 0.1.0
