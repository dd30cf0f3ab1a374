# The robots of the paper "One Policy to Run Them All" (CoRL 2024), copied from its appendix:
# table 1 (tab:robot_details: morphology, J, kp, kd, sigma_a, mass kg, L W H m) and
# table 3 (tab:reward_coefficients: T1..T14 and the curriculum length T).
# Coefficient names follow urma_cli.registry.REWARD_TERMS (T1..T14 in order).
# honey_badger is NOT in the paper's tables (the paper only deploys it as an unseen real robot
# with 12 joints): its values are chosen as "silver_badger minus the spine joint"
# (source: chosen), see templates/README.md.
robots:
  anymal_b:
    display_name: ANYbotics ANYmal B
    source: paper
    morphology: quadruped
    joints: 12
    kp: 80.0
    kd: 2.0
    sigma_a: 0.5
    mass: 33.3
    size: [1.21, 0.81, 1.37]
    rewards:
      xy_velocity: 2.0
      yaw_rate: 1.0
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.0
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 2.0e-4
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 20000000
  anymal_c:
    display_name: ANYbotics ANYmal C
    source: paper
    morphology: quadruped
    joints: 12
    kp: 80.0
    kd: 2.0
    sigma_a: 0.5
    mass: 45.0
    size: [1.09, 0.88, 0.91]
    rewards:
      xy_velocity: 2.0
      yaw_rate: 1.0
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.0
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 2.0e-4
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 20000000
  barkour_v0:
    display_name: Google Barkour v0
    source: paper
    morphology: quadruped
    joints: 12
    kp: 20.0
    kd: 0.5
    sigma_a: 0.25
    mass: 11.5
    size: [0.70, 0.38, 0.45]
    rewards:
      xy_velocity: 3.0
      yaw_rate: 1.5
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.0
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 2.0e-4
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 15000000
  barkour_vb:
    display_name: Google Barkour vB
    source: paper
    morphology: quadruped
    joints: 12
    kp: 30.0
    kd: 0.5
    sigma_a: 0.25
    mass: 11.5
    size: [0.73, 0.48, 0.49]
    rewards:
      xy_velocity: 2.0
      yaw_rate: 1.0
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.0
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 2.0e-4
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 15000000
  silver_badger:
    display_name: MAB Robotics Silver Badger
    source: paper
    morphology: quadruped
    joints: 13
    kp: 20.0
    kd: 0.5
    sigma_a: 0.25
    mass: 13.12
    size: [0.78, 0.41, 0.52]
    rewards:
      xy_velocity: 2.0
      yaw_rate: 1.0
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.0
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 2.0e-4
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 12000000
  bittle:
    display_name: Petoi Bittle
    source: paper
    morphology: quadruped
    joints: 8
    kp: 25.0
    kd: 0.5
    sigma_a: 0.6
    mass: 0.2
    size: [0.17, 0.12, 0.12]
    rewards:
      xy_velocity: 5.0
      yaw_rate: 2.5
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.0
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 2.0e-4
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 40000000
  unitree_a1:
    display_name: Unitree A1
    source: paper
    morphology: quadruped
    joints: 12
    kp: 20.0
    kd: 0.5
    sigma_a: 0.25
    mass: 12.5
    size: [0.67, 0.43, 0.48]
    rewards:
      xy_velocity: 2.0
      yaw_rate: 1.0
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.0
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 2.0e-4
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 12000000
  unitree_go1:
    display_name: Unitree Go1
    source: paper
    morphology: quadruped
    joints: 12
    kp: 20.0
    kd: 0.5
    sigma_a: 0.25
    mass: 12.7
    size: [0.70, 0.42, 0.48]
    rewards:
      xy_velocity: 2.0
      yaw_rate: 1.0
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.0
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 2.0e-4
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 12000000
  unitree_go2:
    display_name: Unitree Go2
    source: paper
    morphology: quadruped
    joints: 12
    kp: 20.0
    kd: 0.5
    sigma_a: 0.3
    mass: 15.2
    size: [0.75, 0.44, 0.48]
    rewards:
      xy_velocity: 2.0
      yaw_rate: 1.0
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.0
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 2.0e-4
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 12000000
  cassie:
    display_name: Agility Robotics Cassie
    source: paper
    morphology: biped
    joints: 10
    kp: 70.0
    kd: 2.0
    sigma_a: 0.6
    mass: 33.3
    size: [0.60, 0.60, 1.26]
    rewards:
      xy_velocity: 3.0
      yaw_rate: 1.5
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.0
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 2.0e-5
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 50000000
  talos:
    display_name: PAL Robotics Talos
    source: paper
    morphology: humanoid
    joints: 24
    kp: 80.0
    kd: 2.0
    sigma_a: 0.75
    mass: 93.3
    size: [0.46, 1.10, 1.65]
    rewards:
      xy_velocity: 4.0
      yaw_rate: 2.0
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.2
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 2.0e-5
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 80000000
  op3:
    display_name: Robotis OP3
    source: paper
    morphology: humanoid
    joints: 20
    kp: 21.0
    kd: 0.5
    sigma_a: 0.6
    mass: 3.1
    size: [0.24, 0.28, 0.53]
    rewards:
      xy_velocity: 4.0
      yaw_rate: 2.0
      z_velocity: 2.0
      ang_vel_rp: 0.1
      orientation: 0.2
      nominal_pose: 0.4
      joint_limits: 10.0
      joint_acc: 1.2e-6
      torque: 4.0e-4
      action_rate: 6.0e-3
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 40000000
  nao_v5:
    display_name: SoftBank Nao V5
    source: paper
    morphology: humanoid
    joints: 22
    kp: 30.0
    kd: 0.5
    sigma_a: 0.6
    mass: 5.3
    size: [0.17, 0.43, 0.59]
    rewards:
      xy_velocity: 4.0
      yaw_rate: 2.0
      z_velocity: 2.0
      ang_vel_rp: 0.1
      orientation: 0.2
      nominal_pose: 0.15
      joint_limits: 10.0
      joint_acc: 1.2e-6
      torque: 4.0e-4
      action_rate: 6.0e-3
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 40000000
  unitree_g1:
    display_name: Unitree G1
    source: paper
    morphology: humanoid
    joints: 23
    kp: 45.0
    kd: 1.0
    sigma_a: 0.5
    mass: 32.2
    size: [0.29, 0.55, 1.26]
    rewards:
      xy_velocity: 3.0
      yaw_rate: 1.5
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.2
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 5.0e-5
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 50000000
  unitree_h1:
    display_name: Unitree H1
    source: paper
    morphology: humanoid
    joints: 19
    kp: 60.0
    kd: 2.0
    sigma_a: 0.75
    mass: 51.4
    size: [0.55, 0.83, 1.77]
    rewards:
      xy_velocity: 2.0
      yaw_rate: 1.0
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.2
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 2.0e-5
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 50000000
  hexapod:
    display_name: Custom Hexapod
    source: paper
    morphology: hexapod
    joints: 18
    kp: 30.0
    kd: 0.5
    sigma_a: 0.6
    mass: 1.9
    size: [0.43, 0.56, 0.24]
    rewards:
      xy_velocity: 4.0
      yaw_rate: 2.0
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.0
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 2.0e-4
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 15000000
  honey_badger:
    display_name: MAB Robotics Honey Badger
    source: chosen
    note: >-
      Not in the paper's tables (unseen real robot, 12 joints). Chosen as silver_badger minus
      the spine: same gains, sigma_a, reward coefficients and curriculum; 12 joints; the spine
      actuator and its bracket (about 0.5 kg) and 4 cm of trunk length removed.
    morphology: quadruped
    joints: 12
    kp: 20.0
    kd: 0.5
    sigma_a: 0.25
    mass: 12.6
    size: [0.74, 0.41, 0.52]
    rewards:
      xy_velocity: 2.0
      yaw_rate: 1.0
      z_velocity: 2.0
      ang_vel_rp: 0.05
      orientation: 0.2
      nominal_pose: 0.0
      joint_limits: 10.0
      joint_acc: 2.5e-7
      torque: 2.0e-4
      action_rate: 0.01
      height: 30.0
      collisions: 1.0
      air_time: 0.1
      symmetry: 0.5
    curriculum_steps: 12000000
