bbox:
  min: [-0.38834, -0.184343, -0.342216]
  max: [0.346277, 0.186925, 0.0888212]
mass: 16.085
size: [0.734617, 0.371268, 0.431038]
joints:
- name: FL_hip_joint
  position: [0.1934, 0.0465, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.068
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.0472, 1.0472]
- name: FL_thigh_joint
  position: [0.1934, 0.141779, 0.006489]
  axis: [4.90458e-18, 0.997689, 0.0679476]
  child_joints: 1
  nominal: 0.785
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.5708, 3.4907]
- name: FL_calf_joint
  position: [0.0428462, 0.152017, -0.143836]
  axis: [0.0, 0.997689, 0.0679476]
  child_joints: 0
  nominal: -1.44
  torque_limit: 45.43
  velocity_limit: 15.7
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.7227, -0.83776]
- name: FR_hip_joint
  position: [0.1934, -0.0465, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: -0.068
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.0472, 1.0472]
- name: FR_thigh_joint
  position: [0.1934, -0.141779, 0.006489]
  axis: [-4.90458e-18, 0.997689, -0.0679476]
  child_joints: 1
  nominal: 0.785
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.5708, 3.4907]
- name: FR_calf_joint
  position: [0.0428462, -0.152017, -0.143836]
  axis: [0.0, 0.997689, -0.0679476]
  child_joints: 0
  nominal: -1.44
  torque_limit: 45.43
  velocity_limit: 15.7
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.7227, -0.83776]
- name: RL_hip_joint
  position: [-0.1934, 0.0465, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.068
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.0472, 1.0472]
- name: RL_thigh_joint
  position: [-0.1934, 0.141779, 0.006489]
  axis: [4.90458e-18, 0.997689, 0.0679476]
  child_joints: 1
  nominal: 0.785
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.5236, 4.5379]
- name: RL_calf_joint
  position: [-0.343954, 0.152017, -0.143836]
  axis: [0.0, 0.997689, 0.0679476]
  child_joints: 0
  nominal: -1.44
  torque_limit: 45.43
  velocity_limit: 15.7
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.7227, -0.83776]
- name: RR_hip_joint
  position: [-0.1934, -0.0465, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: -0.068
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.0472, 1.0472]
- name: RR_thigh_joint
  position: [-0.1934, -0.141779, 0.006489]
  axis: [-4.90458e-18, 0.997689, -0.0679476]
  child_joints: 1
  nominal: 0.785
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.5236, 4.5379]
- name: RR_calf_joint
  position: [-0.343954, -0.152017, -0.143836]
  axis: [0.0, 0.997689, -0.0679476]
  child_joints: 0
  nominal: -1.44
  torque_limit: 45.43
  velocity_limit: 15.7
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.7227, -0.83776]
feet:
- name: FL_foot
  position: [0.171626, 0.164186, -0.321983]
- name: FR_foot
  position: [0.171626, -0.164114, -0.321988]
- name: RL_foot
  position: [-0.215174, 0.164186, -0.321983]
- name: RR_foot
  position: [-0.215174, -0.164114, -0.321988]
