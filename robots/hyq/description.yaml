bbox:
  min: [-0.644898, -0.345817, -0.59926]
  max: [0.644898, 0.345817, 0.269998]
mass: 86.774
size: [1.2898, 0.691634, 0.869257]
joints:
- name: lf_haa_joint
  position: [0.3735, 0.207, 0.0]
  axis: [-1.0, -2.06845e-13, 4.89675e-12]
  child_joints: 1
  nominal: -0.2
  torque_limit: 150.0
  velocity_limit: 12.0
  damping: 0.1
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.22173, 0.436332]
- name: lf_hfe_joint
  position: [0.3735, 0.222894, -0.0784053]
  axis: [-4.12657e-12, 0.980067, 0.198669]
  child_joints: 1
  nominal: 0.75
  torque_limit: 150.0
  velocity_limit: 12.0
  damping: 0.1
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.872665, 1.22173]
- name: lf_kfe_joint
  position: [0.134926, 0.273771, -0.329392]
  axis: [-4.12653e-12, 0.980067, 0.198669]
  child_joints: 0
  nominal: -1.5
  torque_limit: 150.0
  velocity_limit: 12.0
  damping: 0.1
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.44346, -0.349066]
- name: rf_haa_joint
  position: [0.3735, -0.207, 0.0]
  axis: [1.0, 0.0, 4.89664e-12]
  child_joints: 1
  nominal: -0.2
  torque_limit: 150.0
  velocity_limit: 12.0
  damping: 0.1
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.22173, 0.436332]
- name: rf_hfe_joint
  position: [0.3735, -0.222894, -0.0784053]
  axis: [5.86949e-12, 0.980067, -0.198669]
  child_joints: 1
  nominal: 0.75
  torque_limit: 150.0
  velocity_limit: 12.0
  damping: 0.1
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-0.872665, 1.22173]
- name: rf_kfe_joint
  position: [0.134926, -0.273771, -0.329392]
  axis: [5.86947e-12, 0.980067, -0.198669]
  child_joints: 0
  nominal: -1.5
  torque_limit: 150.0
  velocity_limit: 12.0
  damping: 0.1
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-2.44346, -0.349066]
- name: lh_haa_joint
  position: [-0.3735, 0.207, 0.0]
  axis: [-1.0, -2.06845e-13, 4.89675e-12]
  child_joints: 1
  nominal: -0.2
  torque_limit: 150.0
  velocity_limit: 12.0
  damping: 0.1
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.22173, 0.436332]
- name: lh_hfe_joint
  position: [-0.3735, 0.222894, -0.0784053]
  axis: [-4.12653e-12, 0.980067, 0.198669]
  child_joints: 1
  nominal: -0.75
  torque_limit: 150.0
  velocity_limit: 12.0
  damping: 0.1
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.22173, 0.872665]
- name: lh_kfe_joint
  position: [-0.134926, 0.273771, -0.329392]
  axis: [-4.12655e-12, 0.980067, 0.198669]
  child_joints: 0
  nominal: 1.5
  torque_limit: 150.0
  velocity_limit: 12.0
  damping: 0.1
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.349066, 2.44346]
- name: rh_haa_joint
  position: [-0.3735, -0.207, 0.0]
  axis: [1.0, 0.0, 4.89664e-12]
  child_joints: 1
  nominal: -0.2
  torque_limit: 150.0
  velocity_limit: 12.0
  damping: 0.1
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.22173, 0.436332]
- name: rh_hfe_joint
  position: [-0.3735, -0.222894, -0.0784053]
  axis: [5.86947e-12, 0.980067, -0.198669]
  child_joints: 1
  nominal: -0.75
  torque_limit: 150.0
  velocity_limit: 12.0
  damping: 0.1
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [-1.22173, 0.872665]
- name: rh_kfe_joint
  position: [-0.134926, -0.273771, -0.329392]
  axis: [5.86947e-12, 0.980067, -0.198669]
  child_joints: 0
  nominal: 1.5
  torque_limit: 150.0
  velocity_limit: 12.0
  damping: 0.1
  armature: 0.01
  stiffness: 0.0
  friction: 0.0
  range: [0.349066, 2.44346]
feet:
- name: lf_foot
  position: [0.370773, 0.324067, -0.57751]
- name: rf_foot
  position: [0.370773, -0.324067, -0.57751]
- name: lh_foot
  position: [-0.370773, 0.324067, -0.57751]
- name: rh_foot
  position: [-0.370773, -0.324067, -0.57751]
