bbox:
  min: [-0.5245, -0.312721, -0.539104]
  max: [0.5245, 0.312721, 0.1935]
mass: 52.1348
size: [1.049, 0.625443, 0.732604]
joints:
- name: LF_HAA
  position: [0.2999, 0.104, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: -0.1
  torque_limit: 80.0
  velocity_limit: 7.5
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.72, 0.49]
- name: LF_HFE
  position: [0.3598, 0.187391, -0.00836704]
  axis: [4.89662e-12, 0.995004, -0.0998334]
  child_joints: 1
  nominal: 0.7
  torque_limit: 80.0
  velocity_limit: 7.5
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42478, 9.42478]
- name: LF_KFE
  position: [0.176198, 0.265429, -0.235271]
  axis: [4.89661e-12, 0.995004, -0.0998334]
  child_joints: 0
  nominal: -1.0
  torque_limit: 80.0
  velocity_limit: 7.5
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42478, 9.42478]
- name: RF_HAA
  position: [0.2999, -0.104, 0.0]
  axis: [1.0, 0.0, 0.0]
  child_joints: 1
  nominal: 0.1
  torque_limit: 80.0
  velocity_limit: 7.5
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.49, 0.72]
- name: RF_HFE
  position: [0.3598, -0.187391, -0.00836704]
  axis: [-4.89662e-12, 0.995004, 0.0998334]
  child_joints: 1
  nominal: 0.7
  torque_limit: 80.0
  velocity_limit: 7.5
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42478, 9.42478]
- name: RF_KFE
  position: [0.176198, -0.265429, -0.235271]
  axis: [-4.89661e-12, 0.995004, 0.0998334]
  child_joints: 0
  nominal: -1.0
  torque_limit: 80.0
  velocity_limit: 7.5
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42478, 9.42478]
- name: LH_HAA
  position: [-0.2999, 0.104, 0.0]
  axis: [1.0, -2.06823e-13, 1.47412e-29]
  child_joints: 1
  nominal: -0.1
  torque_limit: 80.0
  velocity_limit: 7.5
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.72, 0.49]
- name: LH_HFE
  position: [-0.3598, 0.187391, -0.00836704]
  axis: [4.92326e-12, 0.995004, -0.0998334]
  child_joints: 1
  nominal: -0.7
  torque_limit: 80.0
  velocity_limit: 7.5
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42478, 9.42478]
- name: LH_KFE
  position: [-0.176198, 0.265429, -0.235271]
  axis: [4.92327e-12, 0.995004, -0.0998334]
  child_joints: 0
  nominal: 1.0
  torque_limit: 80.0
  velocity_limit: 7.5
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42478, 9.42478]
- name: RH_HAA
  position: [-0.2999, -0.104, 0.0]
  axis: [1.0, -2.06823e-13, -1.47412e-29]
  child_joints: 1
  nominal: 0.1
  torque_limit: 80.0
  velocity_limit: 7.5
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.49, 0.72]
- name: RH_HFE
  position: [-0.3598, -0.187391, -0.00836704]
  axis: [-4.86992e-12, 0.995004, 0.0998334]
  child_joints: 1
  nominal: -0.7
  torque_limit: 80.0
  velocity_limit: 7.5
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42478, 9.42478]
- name: RH_KFE
  position: [-0.176198, -0.265429, -0.235271]
  axis: [-4.86991e-12, 0.995004, 0.0998334]
  child_joints: 0
  nominal: 1.0
  torque_limit: 80.0
  velocity_limit: 7.5
  damping: 0.0
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-9.42478, 9.42478]
feet:
- name: LF_FOOT
  position: [0.362313, 0.248059, -0.509104]
- name: RF_FOOT
  position: [0.362313, -0.248059, -0.509104]
- name: LH_FOOT
  position: [-0.362313, 0.248059, -0.509104]
- name: RH_FOOT
  position: [-0.362313, -0.248059, -0.509104]
