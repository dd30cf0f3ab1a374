bbox:
  min: [-1.0, -1.0, -0.638453]
  max: [1.0, 1.0, 0.5]
mass: 130.8
size: [2.0, 2.0, 1.13845]
joints:
- name: RLEG_HIP_R
  position: [0.0, -0.09, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 100.0
  velocity_limit: 3.87
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.349066, 1.5708]
- name: RLEG_HIP_P
  position: [0.0, -0.09, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: -0.523586
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.5236, 0.5236]
- name: RLEG_HIP_Y
  position: [0.176746, -0.09, -0.306142]
  axis: [-0.499989, 0.0, 0.866032]
  child_joints: 1
  nominal: 0.0
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.095, 0.7]
- name: RLEG_KNEE
  position: [0.176746, -0.09, -0.306142]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.872665
  torque_limit: 300.0
  velocity_limit: 7.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.0, 2.618]
- name: RLEG_ANKLE_P
  position: [0.0741363, -0.09, -0.588049]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 30.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.0, 2.618]
- name: RLEG_ANKLE_R
  position: [0.0741363, -0.09, -0.588049]
  axis: [0.939688, 0.0, -0.342032]
  child_joints: 0
  nominal: 0.0
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.27, 0.68]
- name: LLEG_HIP_R
  position: [0.0, 0.09, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 100.0
  velocity_limit: 3.87
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.349066, 1.5708]
- name: LLEG_HIP_P
  position: [0.0, 0.09, 0.0]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: -0.349066
  torque_limit: 100.0
  velocity_limit: 3.87
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.349066, 1.5708]
- name: LLEG_HIP_Y
  position: [0.120904, 0.09, -0.332181]
  axis: [-0.34202, 0.0, 0.939693]
  child_joints: 1
  nominal: 0.0
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.5236, 0.5236]
- name: LLEG_KNEE
  position: [0.120904, 0.09, -0.332181]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.7
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.095, 0.7]
- name: LLEG_ANKLE_P
  position: [0.0177717, 0.09, -0.613897]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 300.0
  velocity_limit: 7.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.0, 2.618]
- name: LLEG_ANKLE_R
  position: [0.0177717, 0.09, -0.613897]
  axis: [0.939052, 0.0, -0.343775]
  child_joints: 0
  nominal: 0.0
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.27, 0.68]
- name: WAIST_P
  position: [0.0, 0.0, 0.176]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 30.0
  velocity_limit: 1.76
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.27, 1.27]
- name: WAIST_R
  position: [0.0, 0.0, 0.176]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 30.0
  velocity_limit: 1.76
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.27, 1.27]
- name: CHEST
  position: [0.0, 0.0, 0.526]
  axis: [0.0, 0.0, 1.0]
  child_joints: 2
  nominal: 0.0
  torque_limit: 30.0
  velocity_limit: 1.76
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.27, 1.27]
- name: RARM_SHOULDER_P
  position: [0.0, -0.21, 0.526]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: -0.17453
  torque_limit: 100.0
  velocity_limit: 2.7
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.5708, 0.785398]
- name: RARM_SHOULDER_R
  position: [0.0, -0.21, 0.526]
  axis: [0.984808, 0.0, 0.173645]
  child_joints: 1
  nominal: 0.261799
  torque_limit: 100.0
  velocity_limit: 3.66
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.00872665, 2.87107]
- name: RARM_SHOULDER_Y
  position: [0.0441126, -0.141931, 0.275821]
  axis: [-0.167728, -0.258819, 0.951252]
  child_joints: 1
  nominal: 0.0
  torque_limit: 70.0
  velocity_limit: 4.58
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.42601, 2.42601]
- name: RARM_ELBOW
  position: [0.0441126, -0.141931, 0.275821]
  axis: [-0.0449426, 0.965926, 0.254887]
  child_joints: 1
  nominal: -0.523599
  torque_limit: 70.0
  velocity_limit: 4.58
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.23402, 0.00349066]
- name: RARM_WRIST_Y
  position: [0.201615, -0.0865672, 0.0937854]
  axis: [-0.637661, -0.224144, 0.736985]
  child_joints: 1
  nominal: 0.0
  torque_limit: 20.0
  velocity_limit: 1.95
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.51327, 2.51327]
- name: RARM_WRIST_P
  position: [0.201615, -0.0865672, 0.0937854]
  axis: [-0.0449426, 0.965926, 0.254887]
  child_joints: 1
  nominal: 0.0
  torque_limit: 8.0
  velocity_limit: 1.76
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.37008, 1.37008]
- name: RARM_WRIST_R
  position: [0.201615, -0.0865672, 0.0937854]
  axis: [0.769005, -0.129409, 0.626007]
  child_joints: 0
  nominal: 0.0
  torque_limit: 8.0
  velocity_limit: 1.76
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.680678, 0.680678]
- name: LARM_SHOULDER_P
  position: [0.0, 0.21, 0.526]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.17453
  torque_limit: 100.0
  velocity_limit: 2.7
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.5708, 0.785398]
- name: LARM_SHOULDER_R
  position: [0.0, 0.21, 0.526]
  axis: [0.984808, 0.0, -0.173645]
  child_joints: 1
  nominal: 0.261799
  torque_limit: 100.0
  velocity_limit: 3.66
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.00872665, 2.87107]
- name: LARM_SHOULDER_Y
  position: [-0.0441126, 0.278069, 0.275821]
  axis: [0.167728, -0.258819, 0.951252]
  child_joints: 1
  nominal: 0.0
  torque_limit: 100.0
  velocity_limit: 2.7
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.5708, 0.785398]
- name: LARM_ELBOW
  position: [-0.0441126, 0.278069, 0.275821]
  axis: [0.0449426, 0.965926, 0.254887]
  child_joints: 1
  nominal: -0.523599
  torque_limit: 70.0
  velocity_limit: 4.58
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.42601, 2.42601]
- name: LARM_WRIST_Y
  position: [0.0416328, 0.333433, 0.050895]
  axis: [-0.347147, -0.224144, 0.910631]
  child_joints: 1
  nominal: 0.0
  torque_limit: 70.0
  velocity_limit: 4.58
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.23402, 0.00349066]
- name: LARM_WRIST_P
  position: [0.0416328, 0.333433, 0.050895]
  axis: [0.0449426, 0.965926, 0.254887]
  child_joints: 1
  nominal: 0.0
  torque_limit: 20.0
  velocity_limit: 1.95
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.51327, 2.51327]
- name: LARM_WRIST_R
  position: [0.0416328, 0.333433, 0.050895]
  axis: [0.936733, -0.129409, 0.325245]
  child_joints: 0
  nominal: 0.0
  torque_limit: 8.0
  velocity_limit: 1.76
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.37008, 1.37008]
feet:
- name: r_ankle
  position: [0.0741363, -0.09, -0.588049]
- name: l_ankle
  position: [0.0177717, 0.09, -0.613897]
