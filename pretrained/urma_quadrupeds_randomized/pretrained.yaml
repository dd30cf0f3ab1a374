name: urma_quadrupeds_randomized
source_run: /tmp/s27/ftUU
checkpoint: ckpt_00000196.json
robots: [unitree_a1, unitree_go1, unitree_go2, anymal_c]
arch: urma
preset: cpu
steps_per_robot: 802816
global_step: 3211264
iteration: 196
wall_time_s: 1074.3
wall_time_h: 0.3
saved_at: '2026-12-25T17:28:54'
command: urma finetune --from pretrained --target unitree_a1,unitree_go1,unitree_go2,anymal_c --steps
  800000 --randomize-after 0 --randomize-part physics --randomize-only control_unseen,observation_dropout
  --threads 2 --run-dir U (25 min), then urma finetune --from U --target unitree_a1,unitree_go1,unitree_go2,anymal_c
  --steps 800000 --randomize-after 0 --randomize-part physics --randomize-only control_unseen,observation_dropout
  --lr-divisor 1 --threads 2 (18 min on the quiet machine)
files: [config.yaml, checkpoints/ckpt_00000196.json, checkpoints/ckpt_00000196.msgpack, metrics.csv, curves.png]
shipped_at: '2026-12-25T17:35:00'
urma_version: 0.1.0
