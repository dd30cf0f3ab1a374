bbox:
  min: [-0.352741, -0.14675, -0.273826]
  max: [0.279, 0.14675, 0.057]
mass: 13.1005
size: [0.631741, 0.2935, 0.330826]
joints:
- name: FR_hip_joint
  position: [0.1881, -0.04675, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.01
  armature: 0.01
  stiffness: 0.0
  friction: 0.2
  range: [-0.863, 0.863]
- name: FR_thigh_joint
  position: [0.1881, -0.12675, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.8
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.01
  armature: 0.01
  stiffness: 0.0
  friction: 0.2
  range: [-0.686, 4.501]
- name: FR_calf_joint
  position: [0.0353032, -0.12675, -0.148399]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: -1.853
  torque_limit: 35.55
  velocity_limit: 20.06
  damping: 0.01
  armature: 0.01
  stiffness: 0.0
  friction: 0.2
  range: [-2.818, -0.888]
- name: FL_hip_joint
  position: [0.1881, 0.04675, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.01
  armature: 0.01
  stiffness: 0.0
  friction: 0.2
  range: [-0.863, 0.863]
- name: FL_thigh_joint
  position: [0.1881, 0.12675, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.8
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.01
  armature: 0.01
  stiffness: 0.0
  friction: 0.2
  range: [-0.686, 4.501]
- name: FL_calf_joint
  position: [0.0353032, 0.12675, -0.148399]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: -1.853
  torque_limit: 35.55
  velocity_limit: 20.06
  damping: 0.01
  armature: 0.01
  stiffness: 0.0
  friction: 0.2
  range: [-2.818, -0.888]
- name: RR_hip_joint
  position: [-0.1881, -0.04675, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.01
  armature: 0.01
  stiffness: 0.0
  friction: 0.2
  range: [-0.863, 0.863]
- name: RR_thigh_joint
  position: [-0.1881, -0.12675, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.8
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.01
  armature: 0.01
  stiffness: 0.0
  friction: 0.2
  range: [-0.686, 4.501]
- name: RR_calf_joint
  position: [-0.340897, -0.12675, -0.148399]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: -1.853
  torque_limit: 35.55
  velocity_limit: 20.06
  damping: 0.01
  armature: 0.01
  stiffness: 0.0
  friction: 0.2
  range: [-2.818, -0.888]
- name: RL_hip_joint
  position: [-0.1881, 0.04675, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.01
  armature: 0.01
  stiffness: 0.0
  friction: 0.2
  range: [-0.863, 0.863]
- name: RL_thigh_joint
  position: [-0.1881, 0.12675, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.8
  torque_limit: 23.7
  velocity_limit: 30.1
  damping: 0.01
  armature: 0.01
  stiffness: 0.0
  friction: 0.2
  range: [-0.686, 4.501]
- name: RL_calf_joint
  position: [-0.340897, 0.12675, -0.148399]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: -1.853
  torque_limit: 35.55
  velocity_limit: 20.06
  damping: 0.01
  armature: 0.01
  stiffness: 0.0
  friction: 0.2
  range: [-2.818, -0.888]
feet:
- name: FR_foot
  position: [0.220381, -0.12675, -0.253826]
- name: FL_foot
  position: [0.220381, 0.12675, -0.253826]
- name: RR_foot
  position: [-0.155819, -0.12675, -0.253826]
- name: RL_foot
  position: [-0.155819, 0.12675, -0.253826]
