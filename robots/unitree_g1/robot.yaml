name: unitree_g1
display_name: Unitree G1
morphology: humanoid
held_out: false
source: {file: 'package://g1_description/urdf/g1_29dof_rev_1_0.urdf', format: urdf, pose: 'heuristic:
    zero clipped into range', command: 'urma add-robot package://g1_description/urdf/g1_29dof_rev_1_0.urdf
    --name unitree_g1 --fix ''waist_roll_joint,waist_pitch_joint,*_wrist_pitch_joint,*_wrist_yaw_joint'''}
trunk: pelvis
joints: [left_hip_pitch_joint, left_hip_roll_joint, left_hip_yaw_joint, left_knee_joint, left_ankle_pitch_joint,
  left_ankle_roll_joint, right_hip_pitch_joint, right_hip_roll_joint, right_hip_yaw_joint, right_knee_joint,
  right_ankle_pitch_joint, right_ankle_roll_joint, waist_yaw_joint, left_shoulder_pitch_joint, left_shoulder_roll_joint,
  left_shoulder_yaw_joint, left_elbow_joint, left_wrist_roll_joint, right_shoulder_pitch_joint, right_shoulder_roll_joint,
  right_shoulder_yaw_joint, right_elbow_joint, right_wrist_roll_joint]
feet:
- {name: left_ankle_roll_link, body: left_ankle_roll_link, geom: left_ankle_roll_link}
- {name: right_ankle_roll_link, body: right_ankle_roll_link, geom: right_ankle_roll_link}
foot_observations: true
symmetry_pairs:
- [left_ankle_roll_link, right_ankle_roll_link]
nominal_pose: {left_hip_pitch_joint: 0.0, left_hip_roll_joint: 0.0, left_hip_yaw_joint: 0.0, left_knee_joint: 0.0,
  left_ankle_pitch_joint: 0.0, left_ankle_roll_joint: 0.0, right_hip_pitch_joint: 0.0, right_hip_roll_joint: 0.0,
  right_hip_yaw_joint: 0.0, right_knee_joint: 0.0, right_ankle_pitch_joint: 0.0, right_ankle_roll_joint: 0.0,
  waist_yaw_joint: 0.0, left_shoulder_pitch_joint: 0.0, left_shoulder_roll_joint: 0.0, left_shoulder_yaw_joint: 0.0,
  left_elbow_joint: 0.0, left_wrist_roll_joint: 0.0, right_shoulder_pitch_joint: 0.0, right_shoulder_roll_joint: 0.0,
  right_shoulder_yaw_joint: 0.0, right_elbow_joint: 0.0, right_wrist_roll_joint: 0.0}
nominal_height: 0.791864
locked: {waist_roll_joint: 0.0, waist_pitch_joint: 0.0, left_wrist_pitch_joint: 0.0, left_wrist_yaw_joint: 0.0,
  right_wrist_pitch_joint: 0.0, right_wrist_yaw_joint: 0.0}
termination: {kind: height, min_height: 0.3959}
can_stand: false
stand_note: 'fails urma check''s 10 s hold (trunk sank to 13% of nominal height (below 90% from t=2.41
  s)); stands with 10x stiffer PD: statically unstable at these gains (needs the policy); inverted pendulum
  over the ankles: holding it needs an ankle stiffness of m g h_com = 33.3 kg x 9.81 x 0.703 m = 230 N
  m/rad (115 per ankle) but kp is 45 (the paper''s uniform gains; the policy must balance)'
repairs: []
notes: []
