bbox:
  min: [-0.05, -0.241612, -0.678244]
  max: [0.0990945, 0.341011, 0.5575]
mass: 130.8
size: [0.149094, 0.582623, 1.23574]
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
  nominal: -0.0641
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.5236, 0.5236]
- name: RLEG_HIP_Y
  position: [0.0226438, -0.09, -0.352774]
  axis: [-0.0640561, 0.0, 0.997946]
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
  position: [0.0226438, -0.09, -0.352774]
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
- name: RLEG_ANKLE_P
  position: [0.0418607, -0.09, -0.652158]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.1
  torque_limit: 30.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.0, 2.618]
- name: RLEG_ANKLE_R
  position: [0.0418607, -0.09, -0.652158]
  axis: [0.999356, 0.0, -0.0358923]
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
  nominal: -0.0641
  torque_limit: 100.0
  velocity_limit: 3.87
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.349066, 1.5708]
- name: LLEG_HIP_Y
  position: [0.0226438, 0.09, -0.352774]
  axis: [-0.0640561, 0.0, 0.997946]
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
  position: [0.0226438, 0.09, -0.352774]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.095, 0.7]
- name: LLEG_ANKLE_P
  position: [0.0418607, 0.09, -0.652158]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.1
  torque_limit: 300.0
  velocity_limit: 7.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.0, 2.618]
- name: LLEG_ANKLE_R
  position: [0.0418607, 0.09, -0.652158]
  axis: [0.999356, 0.0, -0.0358923]
  child_joints: 0
  nominal: 0.0
  torque_limit: 160.0
  velocity_limit: 5.8
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.27, 0.68]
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
  nominal: 0.0
  torque_limit: 100.0
  velocity_limit: 2.7
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.5708, 0.785398]
- name: RARM_SHOULDER_R
  position: [0.0, -0.21, 0.526]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.2
  torque_limit: 100.0
  velocity_limit: 3.66
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.00872665, 2.87107]
- name: RARM_SHOULDER_Y
  position: [0.0, -0.15775, 0.268242]
  axis: [0.0, -0.198669, 0.980067]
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
  position: [0.0, -0.15775, 0.268242]
  axis: [6.62898e-18, 0.980067, 0.198669]
  child_joints: 0
  nominal: -0.3
  torque_limit: 70.0
  velocity_limit: 4.58
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.23402, 0.00349066]
- name: LARM_SHOULDER_P
  position: [0.0, 0.21, 0.526]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 100.0
  velocity_limit: 2.7
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.5708, 0.785398]
- name: LARM_SHOULDER_R
  position: [0.0, 0.21, 0.526]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.2
  torque_limit: 100.0
  velocity_limit: 3.66
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.00872665, 2.87107]
- name: LARM_SHOULDER_Y
  position: [0.0, 0.26225, 0.268242]
  axis: [0.0, -0.198669, 0.980067]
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
  position: [0.0, 0.26225, 0.268242]
  axis: [0.0, 0.980067, 0.198669]
  child_joints: 0
  nominal: 0.0
  torque_limit: 70.0
  velocity_limit: 4.58
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.42601, 2.42601]
feet:
- name: r_ankle
  position: [0.0418607, -0.09, -0.652158]
- name: l_ankle
  position: [0.0418607, 0.09, -0.652158]
