bbox:
  min: [-0.624443, -0.23875, -0.527695]
  max: [0.4355, 0.23875, 0.09]
mass: 55.689
size: [1.05994, 0.4775, 0.617695]
joints:
- name: FR_hip_joint
  position: [0.3455, -0.072, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 91.0035
  velocity_limit: 19.69
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.75, 0.75]
- name: FR_thigh_joint
  position: [0.3455, -0.19875, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.8
  torque_limit: 93.33
  velocity_limit: 23.32
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.0, 3.5]
- name: FR_calf_joint
  position: [0.0944254, -0.19875, -0.243847]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: -1.6
  torque_limit: 140.0
  velocity_limit: 15.55
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.6, -0.6]
- name: FL_hip_joint
  position: [0.3455, 0.072, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 91.0035
  velocity_limit: 19.69
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.75, 0.75]
- name: FL_thigh_joint
  position: [0.3455, 0.19875, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.8
  torque_limit: 93.33
  velocity_limit: 23.32
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.0, 3.5]
- name: FL_calf_joint
  position: [0.0944254, 0.19875, -0.243847]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: -1.6
  torque_limit: 140.0
  velocity_limit: 15.55
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.6, -0.6]
- name: RR_hip_joint
  position: [-0.3455, -0.072, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 91.0035
  velocity_limit: 19.69
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.75, 0.75]
- name: RR_thigh_joint
  position: [-0.3455, -0.19875, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.8
  torque_limit: 93.33
  velocity_limit: 23.32
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.0, 3.5]
- name: RR_calf_joint
  position: [-0.596575, -0.19875, -0.243847]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: -1.6
  torque_limit: 140.0
  velocity_limit: 15.55
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.6, -0.6]
- name: RL_hip_joint
  position: [-0.3455, 0.072, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 91.0035
  velocity_limit: 19.69
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.75, 0.75]
- name: RL_thigh_joint
  position: [-0.3455, 0.19875, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.8
  torque_limit: 93.33
  velocity_limit: 23.32
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.0, 3.5]
- name: RL_calf_joint
  position: [-0.596575, 0.19875, -0.243847]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: -1.6
  torque_limit: 140.0
  velocity_limit: 15.55
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.6, -0.6]
feet:
- name: FR_foot
  position: [0.3455, -0.19875, -0.487695]
- name: FL_foot
  position: [0.3455, 0.19875, -0.487695]
- name: RR_foot
  position: [-0.3455, -0.19875, -0.487695]
- name: RL_foot
  position: [-0.3455, 0.19875, -0.487695]
