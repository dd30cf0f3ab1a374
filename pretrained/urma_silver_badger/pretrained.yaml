name: urma_silver_badger
source_run: /tmp/s12/ft_r_s1.0_seed1
checkpoint: ckpt_00000245.json
robots: [silver_badger]
arch: urma
preset: cpu
steps_per_robot: 1003520
global_step: 1003520
iteration: 245
wall_time_s: 1097.7
wall_time_h: 0.3
saved_at: '2026-12-20T13:50:18'
command: urma finetune --from pretrained:urma_quadrupeds --target silver_badger --steps 1000000 --curriculum restart --init-std
  1.0 --seed 1
files: [config.yaml, checkpoints/ckpt_00000245.json, checkpoints/ckpt_00000245.msgpack, metrics.csv, curves.png]
shipped_at: '2026-12-20T13:58:48'
urma_version: 0.1.0
