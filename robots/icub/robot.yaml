name: icub
display_name: icub
morphology: humanoid
held_out: false
source: {file: 'package://icub_description/robots/icub.urdf', format: urdf, pose: 'package://icub_description/srdf/icub.srdf#half_sitting',
  command: 'urma add-robot package://icub_description/robots/icub.urdf --name icub --fix ''neck_*,*_wrist_*'''}
trunk: base_link
joints: [l_hip_pitch, l_hip_roll, l_hip_yaw, l_knee, l_ankle_pitch, l_ankle_roll, r_hip_pitch, r_hip_roll,
  r_hip_yaw, r_knee, r_ankle_pitch, r_ankle_roll, torso_pitch, torso_roll, torso_yaw, l_shoulder_pitch,
  l_shoulder_roll, l_shoulder_yaw, l_elbow, r_shoulder_pitch, r_shoulder_roll, r_shoulder_yaw, r_elbow]
feet:
- {name: l_sole, body: l_ankle_2, geom: l_sole}
- {name: r_sole, body: r_ankle_2, geom: r_sole}
foot_observations: true
symmetry_pairs:
- [r_sole, l_sole]
nominal_pose: {l_hip_pitch: 0.20944, l_hip_roll: 0.08727, l_hip_yaw: 0.0, l_knee: -0.1745, l_ankle_pitch: -0.0279,
  l_ankle_roll: -0.08726, r_hip_pitch: 0.20944, r_hip_roll: 0.08727, r_hip_yaw: 0.0, r_knee: -0.1745,
  r_ankle_pitch: -0.0279, r_ankle_roll: -0.08726, torso_pitch: 0.0, torso_roll: 0.0, torso_yaw: -0.05236,
  l_shoulder_pitch: 0.0, l_shoulder_roll: 0.35, l_shoulder_yaw: 0.5, l_elbow: 0.5, r_shoulder_pitch: 0.0,
  r_shoulder_roll: 0.35, r_shoulder_yaw: 0.5, r_elbow: 0.5}
nominal_height: 0.593888
locked: {neck_yaw: 0.0, l_wrist_prosup: 0.0, l_wrist_yaw: 0.0, l_wrist_pitch: 0.0, neck_pitch: 0.0, neck_roll: 0.0,
  r_wrist_prosup: 0.0, r_wrist_yaw: 0.0, r_wrist_pitch: 0.0}
termination: {kind: height, min_height: 0.2969}
can_stand: false
stand_note: 'fails urma check''s 10 s hold (trunk sank to 23% of nominal height (below 90% from t=1.92
  s)); kp x2, x3, x4 tried: no better; stands with 10x stiffer PD: statically unstable at these gains
  (needs the policy); inverted pendulum over the ankles: holding it needs an ankle stiffness of m g h_com
  = 28.3 kg x 9.81 x 0.479 m = 133 N m/rad (67 per ankle) but kp is 41.557 (the paper''s uniform gains;
  the policy must balance)'
repairs: ['r_hip_1: inertia moments 0, 0, 0 floored at 1e-06', 'r_hip_2: inertia moments -5.42e-20, -5.42e-20,
    0 floored at 1e-06', 'r_upper_leg: inertia moments -1.8e-22, 0, 4.08e-18 floored at 1e-06', 'r_lower_leg:
    inertia moments -6.11e-21, 8.47e-22, 1.11e-18 floored at 1e-06', 'r_ankle_1: inertia moments 4.89e-21,
    3.55e-20, 5.45e-20 floored at 1e-06']
notes: ['28 DAE visual mesh file(s) converted to STL for rendering (cached outside the robot folder),
    material colours per file: icub_chest.dae (2), icub_head.dae (5), icub_l_ankle_1.dae (2), icub_l_foot.dae
    (4), icub_l_forearm.dae (2), icub_l_hand.dae (2), icub_l_hip_1.dae (2), icub_l_hip_2.dae (2), icub_l_shank.dae
    (2), icub_l_shoulder_1.dae (2), icub_l_shoulder_2.dae (2), icub_l_arm.dae (2), icub_l_thigh.dae (2),
    icub_neck_1.dae (2), icub_neck_2.dae (2), icub_r_ankle_1.dae (2), icub_r_foot.dae (4), icub_r_forearm.dae
    (2), icub_r_hand.dae (2), icub_r_hip_1.dae (2), icub_r_hip_2.dae (2), icub_r_shank.dae (2), icub_r_shoulder_1.dae
    (2), icub_r_shoulder_2.dae (2), icub_r_arm.dae (2), icub_r_thigh.dae (2), icub_root_link.dae (2),
    icub_lap_belt_1.dae (2)']
