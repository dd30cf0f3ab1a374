bbox:
  min: [-0.438637, -0.274666, -0.488097]
  max: [0.438637, 0.274666, 0.2]
mass: 30.4754
size: [0.877274, 0.549331, 0.688097]
joints:
- name: LF_HAA
  position: [0.277, 0.116, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: -0.1
  torque_limit: 80.0
  velocity_limit: 15.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42, 9.42]
- name: LF_HFE
  position: [0.3405, 0.156795, -0.00409317]
  axis: [-1.95546e-17, 0.995004, -0.0998334]
  child_joints: 1
  nominal: 0.7
  torque_limit: 80.0
  velocity_limit: 15.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42, 9.42]
- name: LF_KFE
  position: [0.179446, 0.246161, -0.20523]
  axis: [-3.31449e-18, 0.995004, -0.0998334]
  child_joints: 0
  nominal: -1.0
  torque_limit: 80.0
  velocity_limit: 15.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42, 9.42]
- name: RF_HAA
  position: [0.277, -0.116, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.1
  torque_limit: 80.0
  velocity_limit: 15.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42, 9.42]
- name: RF_HFE
  position: [0.3405, -0.156795, -0.00409317]
  axis: [1.95546e-17, 0.995004, 0.0998334]
  child_joints: 1
  nominal: 0.7
  torque_limit: 80.0
  velocity_limit: 15.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42, 9.42]
- name: RF_KFE
  position: [0.179446, -0.246161, -0.20523]
  axis: [3.31449e-18, 0.995004, 0.0998334]
  child_joints: 0
  nominal: -1.0
  torque_limit: 80.0
  velocity_limit: 15.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42, 9.42]
- name: LH_HAA
  position: [-0.277, 0.116, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: -0.1
  torque_limit: 80.0
  velocity_limit: 15.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42, 9.42]
- name: LH_HFE
  position: [-0.3405, 0.156795, -0.00409317]
  axis: [1.95546e-17, 0.995004, -0.0998334]
  child_joints: 1
  nominal: -0.7
  torque_limit: 80.0
  velocity_limit: 15.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42, 9.42]
- name: LH_KFE
  position: [-0.179446, 0.246161, -0.20523]
  axis: [3.31449e-18, 0.995004, -0.0998334]
  child_joints: 0
  nominal: 1.0
  torque_limit: 80.0
  velocity_limit: 15.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42, 9.42]
- name: RH_HAA
  position: [-0.277, -0.116, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.1
  torque_limit: 80.0
  velocity_limit: 15.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42, 9.42]
- name: RH_HFE
  position: [-0.3405, -0.156795, -0.00409317]
  axis: [-1.95546e-17, 0.995004, 0.0998334]
  child_joints: 1
  nominal: -0.7
  torque_limit: 80.0
  velocity_limit: 15.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42, 9.42]
- name: RH_KFE
  position: [-0.179446, -0.246161, -0.20523]
  axis: [-3.31449e-18, 0.995004, 0.0998334]
  child_joints: 0
  nominal: 1.0
  torque_limit: 80.0
  velocity_limit: 15.0
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42, 9.42]
feet:
- name: LF_FOOT
  position: [0.363044, 0.20079, -0.457097]
- name: RF_FOOT
  position: [0.363044, -0.20079, -0.457097]
- name: LH_FOOT
  position: [-0.363044, 0.20079, -0.457097]
- name: RH_FOOT
  position: [-0.363044, -0.20079, -0.457097]
