name: urma_quadrupeds_signed
source_run: /tmp/s15/ship_run
checkpoint: ckpt_00000245.json
robots: [unitree_a1, unitree_go1, unitree_go2, anymal_c]
arch: urma
preset: cpu
steps_per_robot: 1003520
global_step: 4014080
iteration: 245
wall_time_s: 4619.5
wall_time_h: 1.28
saved_at: '2026-12-20T23:27:35'
command: 'urma finetune --from pretrained:urma_quadrupeds --target unitree_a1,unitree_go1,unitree_go2,anymal_c --steps
  1000000 --curriculum continue --init-std parent --no-reward-clip'
files: [config.yaml, checkpoints/ckpt_00000245.json, checkpoints/ckpt_00000245.msgpack, metrics.csv, curves.png]
shipped_at: '2026-12-21T00:27:18'
urma_version: 0.1.0
