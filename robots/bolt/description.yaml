bbox:
  min: [-0.172675, -0.109701, -0.348838]
  max: [0.0905, 0.109701, 0.0757587]
mass: 1.25388
size: [0.263175, 0.219401, 0.424596]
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
  nominal: 0.785398
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: FL_KFE
  position: [-0.141421, 0.059982, -0.187318]
  axis: [1.96262e-17, 0.955336, -0.29552]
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
  nominal: 0.785398
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: FR_KFE
  position: [-0.141421, -0.059982, -0.187318]
  axis: [-1.96262e-17, 0.955336, 0.29552]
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
  position: [-4.96781e-06, 0.027028, -0.340588]
- name: FR_FOOT
  position: [-4.96781e-06, -0.027028, -0.340588]
