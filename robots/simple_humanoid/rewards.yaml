coefficients: {xy_velocity: 3.0, yaw_rate: 1.5, z_velocity: 2.0, ang_vel_rp: 0.05, orientation: 0.2, nominal_pose: 0.2,
  joint_limits: 10.0, joint_acc: 2.614e-07, torque: 5.0e-06, action_rate: 0.01, height: 30.0, collisions: 1.0,
  air_time: 0.1, symmetry: 0.5}
curriculum_steps: 50000000
scaffolded_from: unitree_g1
