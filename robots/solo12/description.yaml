bbox:
  min: [-0.2241, -0.183782, -0.239228]
  max: [0.2241, 0.183782, 0.0317272]
mass: 2.5
size: [0.4482, 0.367563, 0.270955]
joints:
- name: FL_HAA
  position: [0.1946, 0.0875, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.1
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: FL_HFE
  position: [0.1946, 0.10143, 0.00139767]
  axis: [0.0, 0.995004, 0.0998334]
  child_joints: 1
  nominal: 0.8
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: FL_KFE
  position: [0.079823, 0.149822, -0.10578]
  axis: [1.96241e-17, 0.995004, 0.0998334]
  child_joints: 0
  nominal: -1.6
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: FR_HAA
  position: [0.1946, -0.0875, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: -0.1
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: FR_HFE
  position: [0.1946, -0.10143, 0.00139767]
  axis: [0.0, 0.995004, -0.0998334]
  child_joints: 1
  nominal: 0.8
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: FR_KFE
  position: [0.079823, -0.149822, -0.10578]
  axis: [-1.96241e-17, 0.995004, -0.0998334]
  child_joints: 0
  nominal: -1.6
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: HL_HAA
  position: [-0.1946, 0.0875, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.1
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: HL_HFE
  position: [-0.1946, 0.10143, 0.00139767]
  axis: [0.0, 0.995004, 0.0998334]
  child_joints: 1
  nominal: -0.8
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: HL_KFE
  position: [-0.079823, 0.149822, -0.10578]
  axis: [-1.96241e-17, 0.995004, 0.0998334]
  child_joints: 0
  nominal: 1.6
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: HR_HAA
  position: [-0.1946, -0.0875, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: -0.1
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: HR_HFE
  position: [-0.1946, -0.10143, 0.00139767]
  axis: [0.0, 0.995004, -0.0998334]
  child_joints: 1
  nominal: -0.8
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
- name: HR_KFE
  position: [-0.079823, -0.149822, -0.10578]
  axis: [1.96241e-17, 0.995004, -0.0998334]
  child_joints: 0
  nominal: 1.6
  torque_limit: 1000.0
  velocity_limit: 1000.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-10.0, 10.0]
feet:
- name: FL_FOOT
  position: [0.194925, 0.16296, -0.230978]
- name: FR_FOOT
  position: [0.194925, -0.16296, -0.230978]
- name: HL_FOOT
  position: [-0.194925, 0.16296, -0.230978]
- name: HR_FOOT
  position: [-0.194925, -0.16296, -0.230978]
