train:
  robots: [unitree_a1, unitree_go1, unitree_go2, anymal_c]
  arch: urma
  preset: cpu
  steps: 800000
  envs_per_robot: 64
  rollout_steps: 64
  seed: 0
  checkpoint_every: 250000
  keep_checkpoints: 3
  layer_norm: true
  init_temperature: 0.1
  decoder_readout: false
  std_head: paper
  desc_contrast: false
  actor_lin_vel: false
  curriculum_scale: 0.2
  randomize_after: 0
  randomize_ramp: 0
  randomize_groups: [control_unseen, observation_dropout]
  randomize_part: physics
  command_resample_prob: 0.002
  reward_clip: false
  fall_penalty: 0.0
  reward_command_slew: 0.0
  env_threads: 2
  ppo: {gamma: 0.99, gae_lambda: 0.9, clip: 0.1, value_coef: 1.0, entropy_coef: 0.0, max_grad_norm: 5.0,
    learning_rate: 0.000133333, anneal_lr: true, epochs: 2, minibatches: 4, adam_eps: 1.0e-05, warmup_updates: 80,
    target_kl: 0.02, adaptive_kl: 0.01, per_robot_advantages: true}
  batch_size: 16384
  minibatch_size: 4096
robots:
- {name: unitree_a1, morphology: quadruped, joints: 12}
- {name: unitree_go1, morphology: quadruped, joints: 12}
- {name: unitree_go2, morphology: quadruped, joints: 12}
- {name: anymal_c, morphology: quadruped, joints: 12}
env: {envs_per_robot: 64, threads: 2, timestep: 0.005, substeps: 4, episode_steps: 1000, command_resample_prob: 0.002,
  randomization_resample_prob: 0.002, curriculum: true, curriculum_scale: 0.2, reward_clip: false, fall_penalty: 0.0,
  reward_command_slew: 0.0, terrain: false, trunk: false, feet: false, joints: false, control: false,
  control_unseen: true, delay: false, pushes: false, initial_state: false, observation_noise: false, observation_dropout: true,
  unstable_threshold: 1000.0, randomization_strength: 1.0, randomized_part: physics}
parallel: {processes: 1, envs_per_robot: 64, envs_per_robot_per_process: 64}
network:
  arch: urma
  j_max: 12
  f_max: 4
  num_robots: 4
  policy_params: 431648
  head_width: 256
  padding_core: [576, 424, 256]
  layer_norm: true
  decoder_readout: false
  std_head: paper
  desc_contrast: false
  actor_lin_vel: false
finetune:
  parent_run: /tmp/s27/ftU
  parent_checkpoint: ckpt_00000196.json
  parent_robots: [unitree_a1, unitree_go1, unitree_go2, anymal_c]
  parent_steps_per_robot: 802816
  parent_learning_rate: 0.000133333
  learning_rate_divisor: 1.0
  learning_rate: 0.000133333
  targets: [unitree_a1, unitree_go1, unitree_go2, anymal_c]
  unseen_targets: []
  j_max: 12
  f_max: 4
  arch: urma
  optimizer: fresh Adam moments; lr annealed linearly from lr_parent/3 to 0 over the budget
  curriculum: continue
  curriculum_offset: 2580480
  randomize_after: 0
  init_std: null
  lr_scale: parent
  parent_lr_scale: 1.0
  lr_scale_start: 1.0
  auto: [curriculum, init_std, lr_scale]
