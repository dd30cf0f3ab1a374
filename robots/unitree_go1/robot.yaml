name: unitree_go1
display_name: Unitree Go1
morphology: quadruped
held_out: false
source: {file: 'package://go1_description/urdf/go1.urdf', format: urdf, pose: 'package://go1_description/srdf/go1.srdf#standing',
  command: 'urma add-robot package://go1_description/urdf/go1.urdf --name unitree_go1'}
trunk: base
joints: [FR_hip_joint, FR_thigh_joint, FR_calf_joint, FL_hip_joint, FL_thigh_joint, FL_calf_joint, RR_hip_joint,
  RR_thigh_joint, RR_calf_joint, RL_hip_joint, RL_thigh_joint, RL_calf_joint]
feet:
- {name: FR_foot, body: FR_calf, geom: FR_foot}
- {name: FL_foot, body: FL_calf, geom: FL_foot}
- {name: RR_foot, body: RR_calf, geom: RR_foot}
- {name: RL_foot, body: RL_calf, geom: RL_foot}
foot_observations: true
symmetry_pairs:
- [FL_foot, FR_foot]
- [RL_foot, RR_foot]
nominal_pose: {FR_hip_joint: 0.0, FR_thigh_joint: 0.8, FR_calf_joint: -1.853, FL_hip_joint: 0.0, FL_thigh_joint: 0.8,
  FL_calf_joint: -1.853, RR_hip_joint: 0.0, RR_thigh_joint: 0.8, RR_calf_joint: -1.853, RL_hip_joint: 0.0,
  RL_thigh_joint: 0.8, RL_calf_joint: -1.853}
nominal_height: 0.273826
locked: {}
termination: {kind: trunk_contact}
can_stand: true
stand_note: 'holds the nominal pose in urma check''s 10 s hold (PD + feed-forward: height 99%..100% of
  nominal, tilt <= 0.002 rad)'
repairs: []
notes: ['7 DAE visual mesh file(s) converted to STL for rendering (cached outside the robot folder), material
    colours per file: trunk.dae (1), hip.dae (1), thigh_mirror.dae (1), calf.dae (1), thigh.dae (1), depthCamera.dae
    (1), ultraSound.dae (1)']
