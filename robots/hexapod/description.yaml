bbox:
  min: [-0.215105, -0.280209, -0.165186]
  max: [0.215105, 0.280209, 0.075]
mass: 1.9
size: [0.430209, 0.560419, 0.240186]
joints:
- name: LF_coxa_yaw
  position: [0.1035, 0.07, 0.0]
  axis: [0.0, 0.0, 1.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-0.8, 0.8]
- name: LF_femur_pitch
  position: [0.1335, 0.121962, 0.0]
  axis: [0.866026, -0.5, -1.10284e-17]
  child_joints: 1
  nominal: 0.2
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-1.2, 1.5]
- name: LF_tibia_pitch
  position: [0.202105, 0.240788, 0.0278137]
  axis: [0.866026, -0.5, 0.0]
  child_joints: 0
  nominal: -0.2
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-1.6, 1.2]
- name: LM_coxa_yaw
  position: [0.0, 0.07, 0.0]
  axis: [0.0, 0.0, 1.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-0.8, 0.8]
- name: LM_femur_pitch
  position: [1.33227e-17, 0.13, 0.0]
  axis: [1.0, -2.22045e-16, 0.0]
  child_joints: 1
  nominal: 0.2
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-1.2, 1.5]
- name: LM_tibia_pitch
  position: [4.37893e-17, 0.267209, 0.0278137]
  axis: [1.0, -2.22045e-16, -6.16298e-33]
  child_joints: 0
  nominal: -0.2
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-1.6, 1.2]
- name: LR_coxa_yaw
  position: [-0.1035, 0.07, 0.0]
  axis: [0.0, 0.0, 1.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-0.8, 0.8]
- name: LR_femur_pitch
  position: [-0.1335, 0.121962, 0.0]
  axis: [0.866026, 0.5, 0.0]
  child_joints: 1
  nominal: 0.2
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-1.2, 1.5]
- name: LR_tibia_pitch
  position: [-0.202105, 0.240788, 0.0278137]
  axis: [0.866026, 0.5, 1.20185e-17]
  child_joints: 0
  nominal: -0.2
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-1.6, 1.2]
- name: RF_coxa_yaw
  position: [0.1035, -0.07, 0.0]
  axis: [0.0, 0.0, 1.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-0.8, 0.8]
- name: RF_femur_pitch
  position: [0.1335, -0.121962, 0.0]
  axis: [-0.866026, -0.5, 1.10284e-17]
  child_joints: 1
  nominal: 0.2
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-1.2, 1.5]
- name: RF_tibia_pitch
  position: [0.202105, -0.240788, 0.0278137]
  axis: [-0.866026, -0.5, 0.0]
  child_joints: 0
  nominal: -0.2
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-1.6, 1.2]
- name: RM_coxa_yaw
  position: [0.0, -0.07, 0.0]
  axis: [0.0, 0.0, 1.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-0.8, 0.8]
- name: RM_femur_pitch
  position: [1.33227e-17, -0.13, 0.0]
  axis: [-1.0, -2.22045e-16, 0.0]
  child_joints: 1
  nominal: 0.2
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-1.2, 1.5]
- name: RM_tibia_pitch
  position: [4.37893e-17, -0.267209, 0.0278137]
  axis: [-1.0, -2.22045e-16, 6.16298e-33]
  child_joints: 0
  nominal: -0.2
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-1.6, 1.2]
- name: RR_coxa_yaw
  position: [-0.1035, -0.07, 0.0]
  axis: [0.0, 0.0, 1.0]
  child_joints: 1
  nominal: 0.0
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-0.8, 0.8]
- name: RR_femur_pitch
  position: [-0.1335, -0.121962, 0.0]
  axis: [-0.866026, 0.5, 0.0]
  child_joints: 1
  nominal: 0.2
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-1.2, 1.5]
- name: RR_tibia_pitch
  position: [-0.202105, -0.240788, 0.0278137]
  axis: [-0.866026, 0.5, -1.20185e-17]
  child_joints: 0
  nominal: -0.2
  torque_limit: 3.0
  velocity_limit: 8.0
  damping: 0.05
  armature: 0.01
  stiffness: 0.0
  friction: 0.02
  range: [-1.6, 1.2]
feet:
- name: LF_foot
  position: [0.202105, 0.240788, -0.152186]
- name: LM_foot
  position: [4.37893e-17, 0.267209, -0.152186]
- name: LR_foot
  position: [-0.202105, 0.240788, -0.152186]
- name: RF_foot
  position: [0.202105, -0.240788, -0.152186]
- name: RM_foot
  position: [4.37893e-17, -0.267209, -0.152186]
- name: RR_foot
  position: [-0.202105, -0.240788, -0.152186]
