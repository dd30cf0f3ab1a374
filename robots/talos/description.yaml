bbox:
  min: [-0.214047, -0.552784, -1.01978]
  max: [0.225052, 0.551179, 0.674014]
mass: 90.2722
size: [0.439098, 1.10396, 1.6938]
joints:
- name: torso_1_joint
  position: [0.0, 0.0, 0.0722]
  axis: [0.0, 0.0, 1.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 78.0
  velocity_limit: 5.4
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 1.0
  range: [-1.309, 1.309]
- name: torso_2_joint
  position: [0.0, 0.0, 0.0722]
  axis: [0.0, 1.0, 0.0]
  child_joints: 2
  nominal: 0.006761
  torque_limit: 78.0
  velocity_limit: 5.4
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 1.0
  range: [-0.261799, 0.785398]
- name: arm_left_1_joint
  position: [0.00156854, 0.1575, 0.304195]
  axis: [0.00676095, 2.09637e-19, 0.999977]
  child_joints: 1
  nominal: 0.25847
  torque_limit: 44.64
  velocity_limit: 2.7
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 1.0
  range: [-1.5708, 0.523599]
- name: arm_left_2_joint
  position: [-0.0282382, 0.290726, 0.351127]
  axis: [0.96676, 0.255602, -0.00653636]
  child_joints: 1
  nominal: 0.173046
  torque_limit: 22.32
  velocity_limit: 3.66
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 1.0
  range: [0.0, 2.87979]
- name: arm_left_3_joint
  position: [-0.0282382, 0.290726, 0.351127]
  axis: [0.0506694, -0.166464, 0.984745]
  child_joints: 1
  nominal: -0.0002
  torque_limit: 17.86
  velocity_limit: 4.58
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 1.0
  range: [-2.44346, 2.44346]
- name: arm_left_4_joint
  position: [-0.0227348, 0.341279, 0.0821605]
  axis: [-0.250421, 0.952394, 0.173881]
  child_joints: 1
  nominal: -0.525366
  torque_limit: 17.86
  velocity_limit: 4.58
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 1.0
  range: [-2.35619, 0.0]
- name: arm_left_5_joint
  position: [0.0765974, 0.410448, -0.153643]
  axis: [-0.441048, -0.272111, 0.855238]
  child_joints: 0
  nominal: 0.0
  torque_limit: 3.0
  velocity_limit: 1.95
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 1.0
  range: [-2.53073, 2.53073]
- name: arm_right_1_joint
  position: [0.00156854, -0.1575, 0.304195]
  axis: [0.00676095, -2.09637e-19, 0.999977]
  child_joints: 1
  nominal: -0.25847
  torque_limit: 44.64
  velocity_limit: 2.7
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 1.0
  range: [-0.523599, 1.5708]
- name: arm_right_2_joint
  position: [-0.0282382, -0.290726, 0.351127]
  axis: [0.96676, -0.255602, -0.00653636]
  child_joints: 1
  nominal: -0.173046
  torque_limit: 22.32
  velocity_limit: 3.66
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 1.0
  range: [-2.87979, 0.0]
- name: arm_right_3_joint
  position: [-0.0282382, -0.290726, 0.351127]
  axis: [0.0506694, 0.166464, 0.984745]
  child_joints: 1
  nominal: 0.0002
  torque_limit: 17.86
  velocity_limit: 4.58
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 1.0
  range: [-2.44346, 2.44346]
- name: arm_right_4_joint
  position: [-0.0227348, -0.341279, 0.0821605]
  axis: [0.250421, 0.952394, -0.173881]
  child_joints: 1
  nominal: -0.525366
  torque_limit: 17.86
  velocity_limit: 4.58
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 1.0
  range: [-2.35619, 0.0]
- name: arm_right_5_joint
  position: [0.0765974, -0.410448, -0.153643]
  axis: [-0.441048, 0.272111, 0.855238]
  child_joints: 0
  nominal: 0.0
  torque_limit: 3.0
  velocity_limit: 1.95
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 1.0
  range: [-2.53073, 2.53073]
- name: leg_left_1_joint
  position: [-0.02, 0.085, -0.27105]
  axis: [0.0, 0.0, 1.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 100.0
  velocity_limit: 3.87
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.349066, 1.5708]
- name: leg_left_2_joint
  position: [-0.02, 0.085, -0.27105]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.5236, 0.5236]
- name: leg_left_3_joint
  position: [-0.02, 0.085, -0.27105]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: -0.411354
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.095, 0.7]
- name: leg_left_4_joint
  position: [0.131943, 0.085, -0.619351]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.859395
  torque_limit: 300.0
  velocity_limit: 7.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.0, 2.618]
- name: leg_left_5_joint
  position: [-0.00884695, 0.085, -0.912272]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: -0.448041
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.309, 0.768]
- name: leg_left_6_joint
  position: [-0.00884695, 0.085, -0.912272]
  axis: [1.0, 0.0, 0.0]
  child_joints: 0
  nominal: -0.001708
  torque_limit: 100.0
  velocity_limit: 4.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.5236, 0.5236]
- name: leg_right_1_joint
  position: [-0.02, -0.085, -0.27105]
  axis: [0.0, 0.0, 1.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 100.0
  velocity_limit: 3.87
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.5708, 0.349066]
- name: leg_right_2_joint
  position: [-0.02, -0.085, -0.27105]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.5236, 0.5236]
- name: leg_right_3_joint
  position: [-0.02, -0.085, -0.27105]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: -0.411354
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.095, 0.7]
- name: leg_right_4_joint
  position: [0.131943, -0.085, -0.619351]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.859395
  torque_limit: 300.0
  velocity_limit: 7.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.0, 2.618]
- name: leg_right_5_joint
  position: [-0.00884695, -0.085, -0.912272]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: -0.448041
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.309, 0.768]
- name: leg_right_6_joint
  position: [-0.00884695, -0.085, -0.912272]
  axis: [1.0, 0.0, 0.0]
  child_joints: 0
  nominal: -0.001708
  torque_limit: 100.0
  velocity_limit: 4.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.5236, 0.5236]
feet:
- name: left_sole_link
  position: [-0.0147122, 0.084823, -1.00978]
- name: right_sole_link
  position: [-0.0147122, -0.0851772, -1.00978]
