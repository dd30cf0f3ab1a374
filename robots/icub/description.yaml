bbox:
  min: [-0.164793, -0.237934, -0.593888]
  max: [0.14132, 0.231788, 0.447106]
mass: 28.3469
size: [0.306113, 0.469721, 1.04099]
joints:
- name: l_hip_pitch
  position: [0.0, -0.0681, -0.1199]
  axis: [-2.65359e-06, 1.0, -6.13331e-22]
  child_joints: 1
  nominal: 0.20944
  torque_limit: 84.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.767945, 2.30383]
- name: l_hip_roll
  position: [0.0, -0.0681, -0.1199]
  axis: [-0.978149, -2.5956e-06, 0.207905]
  child_joints: 1
  nominal: 0.08727
  torque_limit: 84.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.07694, 0.296706]
- name: l_hip_yaw
  position: [0.0, -0.0681, -0.1199]
  axis: [0.207114, 0.0871535, 0.974427]
  child_joints: 1
  nominal: 0.0
  torque_limit: 40.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.37881, 1.37881]
- name: l_knee
  position: [-0.0463106, -0.0875875, -0.337782]
  axis: [-0.0181196, 0.996195, -0.0852491]
  child_joints: 1
  nominal: -0.1745
  torque_limit: 30.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.18166, 0.401426]
- name: l_ankle_pitch
  position: [-0.0535845, -0.105869, -0.549871]
  axis: [0.0181159, -0.996195, 0.0852493]
  child_joints: 1
  nominal: -0.0279
  torque_limit: 24.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.733038, 0.366519]
- name: l_ankle_roll
  position: [-0.0535845, -0.105869, -0.549871]
  axis: [-0.997911, -0.0127273, 0.0633345]
  child_joints: 0
  nominal: -0.08726
  torque_limit: 11.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.418879, 0.418879]
- name: r_hip_pitch
  position: [0.0, 0.0681, -0.1199]
  axis: [-6.12323e-17, 1.0, -3.7349e-33]
  child_joints: 1
  nominal: 0.20944
  torque_limit: 84.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.767945, 2.30383]
- name: r_hip_roll
  position: [0.0, 0.0681, -0.1199]
  axis: [0.978146, 5.69761e-17, -0.207919]
  child_joints: 1
  nominal: 0.08727
  torque_limit: 84.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.07694, 0.296706]
- name: r_hip_yaw
  position: [0.0, 0.0681, -0.1199]
  axis: [-0.207128, 0.0871629, -0.974423]
  child_joints: 1
  nominal: 0.0
  torque_limit: 40.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.37881, 1.37881]
- name: r_knee
  position: [-0.0463138, 0.0875896, -0.337781]
  axis: [0.0181255, 0.996194, 0.0852575]
  child_joints: 1
  nominal: -0.1745
  torque_limit: 30.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.18166, 0.401426]
- name: r_ankle_pitch
  position: [-0.0535909, 0.105873, -0.54987]
  axis: [-0.0181218, -0.996194, -0.0852576]
  child_joints: 1
  nominal: -0.0279
  torque_limit: 24.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.733038, 0.366519]
- name: r_ankle_roll
  position: [-0.0535909, 0.105873, -0.54987]
  axis: [0.99791, -0.0127307, -0.063357]
  child_joints: 0
  nominal: -0.08726
  torque_limit: 11.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.418879, 0.418879]
- name: torso_pitch
  position: [0.0, 0.0, 0.0]
  axis: [-2.65359e-06, -1.0, -3.11133e-27]
  child_joints: 1
  nominal: 0.0
  torque_limit: 36.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.383972, 1.46608]
- name: torso_roll
  position: [1.17543e-07, -3.1191e-13, 0.032]
  axis: [1.0, -2.6536e-06, -7.34641e-06]
  child_joints: 1
  nominal: 0.0
  torque_limit: 80.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.680678, 0.680678]
- name: torso_yaw
  position: [-0.00549988, 1.45945e-08, 0.032]
  axis: [-7.34642e-06, 1.94945e-11, -1.0]
  child_joints: 2
  nominal: -0.05236
  torque_limit: 80.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.02974, 1.02974]
- name: l_shoulder_pitch
  position: [-0.00497095, -0.110384, 0.1753]
  axis: [-0.207908, -0.978148, 2.47804e-06]
  child_joints: 1
  nominal: 0.0
  torque_limit: 84.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.65806, 0.0872665]
- name: l_shoulder_roll
  position: [-0.00497095, -0.110384, 0.1753]
  axis: [-0.978148, 0.207908, 7.06074e-06]
  child_joints: 1
  nominal: 0.35
  torque_limit: 84.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.0, 2.80649]
- name: l_shoulder_yaw
  position: [-0.00497095, -0.110384, 0.1753]
  axis: [-0.0712973, -0.335402, -0.939373]
  child_joints: 1
  nominal: 0.5
  torque_limit: 34.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.645772, 1.74533]
- name: l_elbow
  position: [-0.0293948, -0.155176, 0.0310388]
  axis: [0.420587, 0.843844, -0.333216]
  child_joints: 0
  nominal: 0.5
  torque_limit: 20.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.0959931, 1.85005]
- name: r_shoulder_pitch
  position: [-0.0165123, 0.109834, 0.1753]
  axis: [0.309015, -0.951057, -3.22086e-06]
  child_joints: 1
  nominal: 0.0
  torque_limit: 84.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.65806, 0.0872665]
- name: r_shoulder_roll
  position: [-0.0165123, 0.109834, 0.1753]
  axis: [0.951057, 0.309015, -6.8617e-06]
  child_joints: 1
  nominal: 0.35
  torque_limit: 84.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.0, 2.80649]
- name: r_shoulder_yaw
  position: [-0.0165123, 0.109834, 0.1753]
  axis: [0.105967, -0.326116, 0.939372]
  child_joints: 1
  nominal: 0.5
  torque_limit: 34.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.645772, 1.74533]
- name: r_elbow
  position: [-0.0454846, 0.151829, 0.031039]
  axis: [-0.506493, 0.795256, 0.333216]
  child_joints: 0
  nominal: 0.5
  torque_limit: 20.0
  velocity_limit: 100.0
  damping: 1.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.0959931, 1.85005]
feet:
- name: l_sole
  position: [-0.0865504, -0.106741, -0.583888]
- name: r_sole
  position: [-0.0865576, 0.106745, -0.583887]
