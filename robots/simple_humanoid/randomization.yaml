resample_probability: 0.002
terrain:
  enabled: true
  friction: [0.001, 2.0]
  contact_stiffness: [500.0, 1500.0]
  contact_damping: [30.0, 130.0]
  gravity: [8.81, 10.81]
trunk:
  enabled: true
  added_mass: [-0.8, 0.8]
  com_shift: [-0.0025, 0.0025]
feet:
  enabled: true
  size_scale: [0.97, 1.03]
joints:
  enabled: true
  torque_limit_scale: [0.5, 1.5]
  velocity_limit_scale: [0.85, 1.15]
  nominal_offset: [-0.01, 0.01]
  range_offset: [-0.05, 0.05]
  damping: [0.0, 0.2]
  armature: [0.009, 0.02]
  stiffness: [0.0, 0.5]
  friction_loss: [0.0, 0.65]
control:
  enabled: true
  kp_offset: [-3.0, 3.0]
  kd_offset: [-0.1, 0.1]
  sigma_a_offset: [-0.03, 0.03]
control_unseen:
  enabled: true
  trunk_mass_scale: [0.75, 1.25]
  kp_scale: [0.75, 1.25]
  kd_scale: [0.75, 1.25]
  motor_strength_scale: [0.75, 1.25]
  joint_position_offset: [-0.05, 0.05]
delay:
  enabled: true
  action_delay_steps: [0, 1]
pushes:
  enabled: true
  probability: 0.002
  modes: [set, add]
  velocity: [-1.0, 1.0]
initial_state:
  enabled: true
  roll_pitch: [-0.19635, 0.19635]
  yaw: [-3.14159, 3.14159]
  joint_position_scale: [0.5, 1.5]
  joint_velocity: [-0.5, 0.5]
  trunk_linear_velocity: [-0.5, 0.5]
  trunk_angular_velocity: [-0.5, 0.5]
observation_noise: {enabled: true, joint_position: 0.01, joint_velocity: 1.5, angular_velocity: 0.2, gravity: 0.05}
observation_dropout: {enabled: true, joint_probability: 0.05, foot_probability: 0.05}
