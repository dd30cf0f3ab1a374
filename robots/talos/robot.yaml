name: talos
display_name: PAL Robotics Talos
morphology: humanoid
held_out: false
source: {file: 'package://talos_data/robots/talos_reduced.urdf', format: urdf, pose: 'package://talos_data/srdf/talos.srdf#half_sitting',
  command: 'urma add-robot package://talos_data/robots/talos_reduced.urdf --name talos --fix ''head_*,gripper_*,arm_*_6_joint,arm_*_7_joint'''}
trunk: base_link
joints: [torso_1_joint, torso_2_joint, arm_left_1_joint, arm_left_2_joint, arm_left_3_joint, arm_left_4_joint,
  arm_left_5_joint, arm_right_1_joint, arm_right_2_joint, arm_right_3_joint, arm_right_4_joint, arm_right_5_joint,
  leg_left_1_joint, leg_left_2_joint, leg_left_3_joint, leg_left_4_joint, leg_left_5_joint, leg_left_6_joint,
  leg_right_1_joint, leg_right_2_joint, leg_right_3_joint, leg_right_4_joint, leg_right_5_joint, leg_right_6_joint]
feet:
- {name: left_sole_link, body: leg_left_6_link, geom: left_sole_link}
- {name: right_sole_link, body: leg_right_6_link, geom: right_sole_link}
foot_observations: true
symmetry_pairs:
- [left_sole_link, right_sole_link]
nominal_pose: {torso_1_joint: 0.0, torso_2_joint: 0.006761, arm_left_1_joint: 0.25847, arm_left_2_joint: 0.173046,
  arm_left_3_joint: -0.0002, arm_left_4_joint: -0.525366, arm_left_5_joint: 0.0, arm_right_1_joint: -0.25847,
  arm_right_2_joint: -0.173046, arm_right_3_joint: 0.0002, arm_right_4_joint: -0.525366, arm_right_5_joint: 0.0,
  leg_left_1_joint: 0.0, leg_left_2_joint: 0.0, leg_left_3_joint: -0.411354, leg_left_4_joint: 0.859395,
  leg_left_5_joint: -0.448041, leg_left_6_joint: -0.001708, leg_right_1_joint: 0.0, leg_right_2_joint: 0.0,
  leg_right_3_joint: -0.411354, leg_right_4_joint: 0.859395, leg_right_5_joint: -0.448041, leg_right_6_joint: -0.001708}
nominal_height: 1.01978
locked: {head_1_joint: 0.0, head_2_joint: 0.0, arm_left_6_joint: 0.0, arm_left_7_joint: 0.1, arm_right_6_joint: 0.0,
  arm_right_7_joint: 0.1, gripper_left_joint: 0.0, gripper_right_joint: 0.0}
termination: {kind: height, min_height: 0.5099}
can_stand: false
stand_note: 'fails urma check''s 10 s hold (trunk sank to 10% of nominal height (below 90% from t=3.24
  s)); stands with 10x stiffer PD: statically unstable at these gains (needs the policy); inverted pendulum
  over the ankles: holding it needs an ankle stiffness of m g h_com = 90.3 kg x 9.81 x 0.877 m = 777 N
  m/rad (388 per ankle) but kp is 80 (the paper''s uniform gains; the policy must balance)'
repairs: []
notes: []
