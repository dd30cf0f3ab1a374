coefficients: {xy_velocity: 4.0, yaw_rate: 2.0, z_velocity: 2.0, ang_vel_rp: 0.05, orientation: 0.2, nominal_pose: 0.2,
  joint_limits: 10.0, joint_acc: 2.727e-07, torque: 1.829e-05, action_rate: 0.01, height: 30.0, collisions: 1.0,
  air_time: 0.1, symmetry: 0.5}
curriculum_steps: 80000000
scaffolded_from: talos
