bbox:
  min: [-0.335815, -0.1508, -0.265713]
  max: [0.2265, 0.1508, 0.057]
mass: 13.741
size: [0.562315, 0.3016, 0.322713]
joints:
- name: FR_hip_joint
  position: [0.1805, -0.047, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 33.5
  velocity_limit: 21.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.802851, 0.802851]
- name: FR_thigh_joint
  position: [0.1805, -0.1308, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.8
  torque_limit: 33.5
  velocity_limit: 21.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.0472, 4.18879]
- name: FR_calf_joint
  position: [0.0370288, -0.1308, -0.139341]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: -1.81
  torque_limit: 33.5
  velocity_limit: 21.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.69653, -0.916298]
- name: FL_hip_joint
  position: [0.1805, 0.047, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 33.5
  velocity_limit: 21.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.802851, 0.802851]
- name: FL_thigh_joint
  position: [0.1805, 0.1308, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.8
  torque_limit: 33.5
  velocity_limit: 21.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.0472, 4.18879]
- name: FL_calf_joint
  position: [0.0370288, 0.1308, -0.139341]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: -1.81
  torque_limit: 33.5
  velocity_limit: 21.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.69653, -0.916298]
- name: RR_hip_joint
  position: [-0.1805, -0.047, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 33.5
  velocity_limit: 21.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.802851, 0.802851]
- name: RR_thigh_joint
  position: [-0.1805, -0.1308, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.8
  torque_limit: 33.5
  velocity_limit: 21.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.0472, 4.18879]
- name: RR_calf_joint
  position: [-0.323971, -0.1308, -0.139341]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: -1.81
  torque_limit: 33.5
  velocity_limit: 21.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.69653, -0.916298]
- name: RL_hip_joint
  position: [-0.1805, 0.047, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 33.5
  velocity_limit: 21.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.802851, 0.802851]
- name: RL_thigh_joint
  position: [-0.1805, 0.1308, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.8
  torque_limit: 33.5
  velocity_limit: 21.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.0472, 4.18879]
- name: RL_calf_joint
  position: [-0.323971, 0.1308, -0.139341]
  axis: [0.0, 1.0, 0.0]
  child_joints: 0
  nominal: -1.81
  torque_limit: 33.5
  velocity_limit: 21.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.69653, -0.916298]
feet:
- name: FR_foot
  position: [0.206395, -0.1308, -0.245713]
- name: FL_foot
  position: [0.206395, 0.1308, -0.245713]
- name: RR_foot
  position: [-0.154605, -0.1308, -0.245713]
- name: RL_foot
  position: [-0.154605, 0.1308, -0.245713]
