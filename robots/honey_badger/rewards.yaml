coefficients: {xy_velocity: 2.0, yaw_rate: 1.0, z_velocity: 2.0, ang_vel_rp: 0.05, orientation: 0.2, nominal_pose: 0.0,
  joint_limits: 10.0, joint_acc: 2.5e-07, torque: 0.0002, action_rate: 0.01, height: 30.0, collisions: 1.0,
  air_time: 0.1, symmetry: 0.5}
curriculum_steps: 12000000
scaffolded_from: honey_badger
