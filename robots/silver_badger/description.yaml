bbox:
  min: [-0.39, -0.205, -0.448688]
  max: [0.39, 0.205, 0.071]
mass: 13.12
size: [0.78, 0.41, 0.519688]
joints:
- name: spine_pitch
  position: [0.0, 0.0, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 2
  nominal: 0.0
  torque_limit: 30.0
  velocity_limit: 15.0
  damping: 0.1
  armature: 0.015
  stiffness: 0.0
  friction: 0.05
  range: [-0.4, 0.4]
- name: FL_hip_abduction
  position: [0.3, 0.1, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 30.0
  velocity_limit: 15.0
  damping: 0.1
  armature: 0.015
  stiffness: 0.0
  friction: 0.05
  range: [-0.6, 0.6]
- name: FL_hip_flexion
  position: [0.3, 0.18, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.4
  torque_limit: 30.0
  velocity_limit: 15.0
  damping: 0.1
  armature: 0.015
  stiffness: 0.0
  friction: 0.05
  range: [-1.2, 2.6]
- name: FL_knee
  position: [0.210434, 0.18, -0.211844]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: -0.8
  torque_limit: 45.0
  velocity_limit: 15.0
  damping: 0.1
  armature: 0.015
  stiffness: 0.0
  friction: 0.05
  range: [-2.7, -0.2]
- name: FR_hip_abduction
  position: [0.3, -0.1, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 30.0
  velocity_limit: 15.0
  damping: 0.1
  armature: 0.015
  stiffness: 0.0
  friction: 0.05
  range: [-0.6, 0.6]
- name: FR_hip_flexion
  position: [0.3, -0.18, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.4
  torque_limit: 30.0
  velocity_limit: 15.0
  damping: 0.1
  armature: 0.015
  stiffness: 0.0
  friction: 0.05
  range: [-1.2, 2.6]
- name: FR_knee
  position: [0.210434, -0.18, -0.211844]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: -0.8
  torque_limit: 45.0
  velocity_limit: 15.0
  damping: 0.1
  armature: 0.015
  stiffness: 0.0
  friction: 0.05
  range: [-2.7, -0.2]
- name: RL_hip_abduction
  position: [-0.3, 0.1, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 30.0
  velocity_limit: 15.0
  damping: 0.1
  armature: 0.015
  stiffness: 0.0
  friction: 0.05
  range: [-0.6, 0.6]
- name: RL_hip_flexion
  position: [-0.3, 0.18, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: -0.4
  torque_limit: 30.0
  velocity_limit: 15.0
  damping: 0.1
  armature: 0.015
  stiffness: 0.0
  friction: 0.05
  range: [-2.6, 1.2]
- name: RL_knee
  position: [-0.210434, 0.18, -0.211844]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: 0.8
  torque_limit: 45.0
  velocity_limit: 15.0
  damping: 0.1
  armature: 0.015
  stiffness: 0.0
  friction: 0.05
  range: [0.2, 2.7]
- name: RR_hip_abduction
  position: [-0.3, -0.1, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 30.0
  velocity_limit: 15.0
  damping: 0.1
  armature: 0.015
  stiffness: 0.0
  friction: 0.05
  range: [-0.6, 0.6]
- name: RR_hip_flexion
  position: [-0.3, -0.18, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: -0.4
  torque_limit: 30.0
  velocity_limit: 15.0
  damping: 0.1
  armature: 0.015
  stiffness: 0.0
  friction: 0.05
  range: [-2.6, 1.2]
- name: RR_knee
  position: [-0.210434, -0.18, -0.211844]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: 0.8
  torque_limit: 45.0
  velocity_limit: 15.0
  damping: 0.1
  armature: 0.015
  stiffness: 0.0
  friction: 0.05
  range: [0.2, 2.7]
feet:
- name: FL_foot
  position: [0.3, 0.18, -0.423688]
- name: FR_foot
  position: [0.3, -0.18, -0.423688]
- name: RL_foot
  position: [-0.3, 0.18, -0.423688]
- name: RR_foot
  position: [-0.3, -0.18, -0.423688]
