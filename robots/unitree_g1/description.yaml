bbox:
  min: [-0.0725741, -0.181584, -0.791864]
  max: [0.241282, 0.181594, 0.530573]
mass: 33.3411
size: [0.313856, 0.363178, 1.32244]
joints:
- name: left_hip_pitch_joint
  position: [0.0, 0.064452, -0.1027]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 88.0
  velocity_limit: 32.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.5307, 2.8798]
- name: left_hip_roll_joint
  position: [0.0, 0.116452, -0.133165]
  axis: [0.984744, 0.0, 0.17401]
  child_joints: 1
  nominal: 0.0
  torque_limit: 139.0
  velocity_limit: 20.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.5236, 2.9671]
- name: left_hip_yaw_joint
  position: [0.0462177, 0.116452, -0.251041]
  axis: [-0.17401, 0.0, 0.984744]
  child_joints: 1
  nominal: 0.0
  torque_limit: 88.0
  velocity_limit: 32.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.7576, 2.7576]
- name: left_knee_joint
  position: [-2.3261e-06, 0.118601, -0.439296]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 139.0
  velocity_limit: 20.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.087267, 2.8798]
- name: left_ankle_pitch_joint
  position: [-2.3261e-06, 0.118506, -0.739306]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 35.0
  velocity_limit: 30.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.87267, 0.5236]
- name: left_ankle_roll_joint
  position: [-2.3261e-06, 0.118506, -0.756864]
  axis: [1.0, 0.0, 0.0]
  child_joints: 0
  nominal: 0.0
  torque_limit: 35.0
  velocity_limit: 30.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.2618, 0.2618]
- name: right_hip_pitch_joint
  position: [0.0, -0.064452, -0.1027]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 88.0
  velocity_limit: 32.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.5307, 2.8798]
- name: right_hip_roll_joint
  position: [0.0, -0.116452, -0.133165]
  axis: [0.984744, 0.0, 0.17401]
  child_joints: 1
  nominal: 0.0
  torque_limit: 139.0
  velocity_limit: 20.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.9671, 0.5236]
- name: right_hip_yaw_joint
  position: [0.0462177, -0.116452, -0.251041]
  axis: [-0.17401, 0.0, 0.984744]
  child_joints: 1
  nominal: 0.0
  torque_limit: 88.0
  velocity_limit: 32.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.7576, 2.7576]
- name: right_knee_joint
  position: [-2.3261e-06, -0.118601, -0.439296]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 139.0
  velocity_limit: 20.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.087267, 2.8798]
- name: right_ankle_pitch_joint
  position: [-2.3261e-06, -0.118506, -0.739306]
  axis: [0.0, 1.0, 0.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 35.0
  velocity_limit: 30.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.87267, 0.5236]
- name: right_ankle_roll_joint
  position: [-2.3261e-06, -0.118506, -0.756864]
  axis: [1.0, 0.0, 0.0]
  child_joints: 0
  nominal: 0.0
  torque_limit: 35.0
  velocity_limit: 30.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.2618, 0.2618]
- name: waist_yaw_joint
  position: [0.0, 0.0, 0.0]
  axis: [0.0, 0.0, 1.0]
  child_joints: 2
  nominal: 0.0
  torque_limit: 88.0
  velocity_limit: 32.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.618, 2.618]
- name: left_shoulder_pitch_joint
  position: [-7.2e-06, 0.10022, 0.29178]
  axis: [0.000199314, 0.961246, 0.275692]
  child_joints: 1
  nominal: 0.0
  torque_limit: 25.0
  velocity_limit: 37.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-3.0892, 2.6704]
- name: left_shoulder_roll_joint
  position: [3.73942e-07, 0.14056, 0.288961]
  axis: [1.0, -0.00019159, -5.4949e-05]
  child_joints: 1
  nominal: 0.0
  torque_limit: 25.0
  velocity_limit: 37.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.5882, 2.2515]
- name: left_shoulder_yaw_joint
  position: [-4.10007e-06, 0.146807, 0.185762]
  axis: [5.49375e-05, -6.00105e-05, 1.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 25.0
  velocity_limit: 37.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.618, 2.618]
- name: left_elbow_joint
  position: [0.0157745, 0.146808, 0.105243]
  axis: [0.000191593, 1.0, 6.0e-05]
  child_joints: 1
  nominal: 0.0
  torque_limit: 25.0
  velocity_limit: 37.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.0472, 2.0944]
- name: left_wrist_roll_joint
  position: [0.115774, 0.148678, 0.0952374]
  axis: [1.0, -0.00019159, -5.4949e-05]
  child_joints: 0
  nominal: 0.0
  torque_limit: 25.0
  velocity_limit: 37.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.97222, 1.97222]
- name: right_shoulder_pitch_joint
  position: [-7.2e-06, -0.10021, 0.29178]
  axis: [-0.000199314, 0.961246, -0.275692]
  child_joints: 1
  nominal: 0.0
  torque_limit: 25.0
  velocity_limit: 37.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-3.0892, 2.6704]
- name: right_shoulder_roll_joint
  position: [3.73942e-07, -0.14055, 0.288961]
  axis: [1.0, 0.00019159, -5.4949e-05]
  child_joints: 1
  nominal: 0.0
  torque_limit: 25.0
  velocity_limit: 37.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.2515, 1.5882]
- name: right_shoulder_yaw_joint
  position: [-4.10007e-06, -0.146797, 0.185762]
  axis: [5.49375e-05, 6.00105e-05, 1.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 25.0
  velocity_limit: 37.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.618, 2.618]
- name: right_elbow_joint
  position: [0.0157745, -0.146798, 0.105243]
  axis: [-0.000191593, 1.0, -6.0e-05]
  child_joints: 1
  nominal: 0.0
  torque_limit: 25.0
  velocity_limit: 37.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.0472, 2.0944]
- name: right_wrist_roll_joint
  position: [0.115774, -0.148668, 0.0952374]
  axis: [1.0, 0.00019159, -5.4949e-05]
  child_joints: 0
  nominal: 0.0
  torque_limit: 25.0
  velocity_limit: 37.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.97222, 1.97222]
feet:
- name: left_ankle_roll_link
  position: [0.0349977, 0.118506, -0.781864]
- name: right_ankle_roll_link
  position: [0.0349977, -0.118506, -0.781864]
