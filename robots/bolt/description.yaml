bbox:
  min: [-0.182289, -0.10978, -0.348098]
  max: [0.0905, 0.10978, 0.0757587]
mass: 1.25388
size: [0.272789, 0.21956, 0.423857]
joints:
- name: FL_HAA
  position: [0.0, 0.0636, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: -0.3
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: FL_HFE
  position: [0.0, 0.0660453, -0.041161]
  axis: [0.0, 0.955336, -0.29552]
  child_joints: 1
  nominal: 0.856598
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: FL_KFE
  position: [-0.151124, 0.063061, -0.177365]
  axis: [2.7924e-18, 0.955336, -0.29552]
  child_joints: 0
  nominal: -1.5708
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: FR_HAA
  position: [0.0, -0.0636, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.3
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: FR_HFE
  position: [0.0, -0.0660453, -0.041161]
  axis: [0.0, 0.955336, 0.29552]
  child_joints: 1
  nominal: 0.856598
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: FR_KFE
  position: [-0.151124, -0.063061, -0.177365]
  axis: [-2.7924e-18, 0.955336, 0.29552]
  child_joints: 0
  nominal: -1.5708
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
feet:
- name: FL_FOOT
  position: [-0.0217357, 0.0272568, -0.339848]
- name: FR_FOOT
  position: [-0.0217357, -0.0272568, -0.339848]
