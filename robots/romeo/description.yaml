bbox:
  min: [-0.133571, -0.38821, -0.840732]
  max: [0.246762, 0.38821, 0.521745]
mass: 40.5294
size: [0.380333, 0.77642, 1.36248]
joints:
- name: LHipYaw
  position: [0.0, 0.096, -0.20004]
  axis: [0.0, 0.0, 1.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 9.2
  velocity_limit: 0.32
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.261799, 0.261799]
- name: LHipRoll
  position: [0.0, 0.096, -0.20004]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 46.6
  velocity_limit: 2.09
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.261799, 0.523599]
- name: LHipPitch
  position: [0.0, 0.096, -0.20004]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: -0.349066
  torque_limit: 46.6
  velocity_limit: 2.09
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.71042, 0.401426]
- name: LKneePitch
  position: [0.109446, 0.096, -0.500742]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.698132
  torque_limit: 38.17
  velocity_limit: 6.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.0, 2.00713]
- name: LAnklePitch
  position: [0.0102606, 0.096, -0.773252]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: -0.349066
  torque_limit: 25.76
  velocity_limit: 2.1
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.523599, 0.785398]
- name: LAnkleRoll
  position: [0.0102606, 0.096, -0.773252]
  axis: [1.0, 0.0, -1.0e-07]
  child_joints: 0
  nominal: 0.0
  torque_limit: 25.76
  velocity_limit: 2.1
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.349066, 0.349066]
- name: RHipYaw
  position: [0.0, -0.096, -0.20004]
  axis: [0.0, 0.0, 1.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 9.2
  velocity_limit: 0.32
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.261799, 0.261799]
- name: RHipRoll
  position: [0.0, -0.096, -0.20004]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 46.6
  velocity_limit: 2.09
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.523599, 0.261799]
- name: RHipPitch
  position: [0.0, -0.096, -0.20004]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: -0.349066
  torque_limit: 46.6
  velocity_limit: 2.09
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.71042, 0.401426]
- name: RKneePitch
  position: [0.109446, -0.096, -0.500742]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.698132
  torque_limit: 38.17
  velocity_limit: 6.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.0, 2.00713]
- name: RAnklePitch
  position: [0.0102606, -0.096, -0.773252]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: -0.349066
  torque_limit: 25.76
  velocity_limit: 2.1
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.523599, 0.785398]
- name: RAnkleRoll
  position: [0.0102606, -0.096, -0.773252]
  axis: [1.0, 0.0, -1.0e-07]
  child_joints: 0
  nominal: 0.0
  torque_limit: 25.76
  velocity_limit: 2.1
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.349066, 0.349066]
- name: TrunkYaw
  position: [0.0, 0.0, 0.2]
  axis: [0.0, 0.0, 1.0]
  child_joints: 2
  nominal: 0.0
  torque_limit: 80.902
  velocity_limit: 1.5
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.785398, 0.785398]
- name: LShoulderPitch
  position: [0.005, 0.19, 0.2]
  axis: [0.417287, 0.894971, -0.157796]
  child_joints: 1
  nominal: 1.5
  torque_limit: 19.095
  velocity_limit: 2.2
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.44478, 2.22041]
- name: LShoulderYaw
  position: [0.005, 0.19, 0.2]
  axis: [0.906498, -0.397636, 0.141937]
  child_joints: 1
  nominal: 0.6
  torque_limit: 9.031
  velocity_limit: 4.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.430472, 1.14032]
- name: LElbowRoll
  position: [0.0851359, 0.326, 0.0692054]
  axis: [0.390907, 0.663415, -0.638022]
  child_joints: 1
  nominal: -0.5
  torque_limit: 7.404
  velocity_limit: 3.7
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.0944, 2.0944]
- name: LElbowYaw
  position: [0.0851359, 0.326, 0.0692054]
  axis: [0.909919, -0.174077, 0.376489]
  child_joints: 0
  nominal: -1.05
  torque_limit: 6.02
  velocity_limit: 4.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.5708, 0.0]
- name: RShoulderPitch
  position: [0.005, -0.19, 0.2]
  axis: [-0.417287, 0.894971, 0.157796]
  child_joints: 1
  nominal: 1.5
  torque_limit: 19.095
  velocity_limit: 2.2
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.44478, 2.22041]
- name: RShoulderYaw
  position: [0.005, -0.19, 0.2]
  axis: [0.906498, 0.397636, 0.141937]
  child_joints: 1
  nominal: -0.6
  torque_limit: 9.031
  velocity_limit: 4.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.14032, 0.430472]
- name: RElbowRoll
  position: [0.0851359, -0.326, 0.0692054]
  axis: [0.390907, -0.663415, -0.638022]
  child_joints: 1
  nominal: 0.5
  torque_limit: 7.404
  velocity_limit: 3.7
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.0944, 2.0944]
- name: RElbowYaw
  position: [0.0851359, -0.326, 0.0692054]
  axis: [0.909919, 0.174077, 0.376489]
  child_joints: 0
  nominal: 1.05
  torque_limit: 6.02
  velocity_limit: 4.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.0, 1.5708]
feet:
- name: l_sole
  position: [0.0434982, 0.103313, -0.830732]
- name: r_sole
  position: [0.0434982, -0.103313, -0.830732]
