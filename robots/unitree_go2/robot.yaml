name: unitree_go2
display_name: Unitree Go2
morphology: quadruped
held_out: false
source: {file: 'package://go2_description/urdf/go2.urdf', format: urdf, pose: 'package://go2_description/srdf/go2.srdf#standing',
  command: 'urma add-robot package://go2_description/urdf/go2.urdf --name unitree_go2'}
trunk: base
joints: [FL_hip_joint, FL_thigh_joint, FL_calf_joint, FR_hip_joint, FR_thigh_joint, FR_calf_joint, RL_hip_joint,
  RL_thigh_joint, RL_calf_joint, RR_hip_joint, RR_thigh_joint, RR_calf_joint]
feet:
- {name: FL_foot, body: FL_calf, geom: FL_foot}
- {name: FR_foot, body: FR_calf, geom: FR_foot}
- {name: RL_foot, body: RL_calf, geom: RL_foot}
- {name: RR_foot, body: RR_calf, geom: RR_foot}
foot_observations: true
symmetry_pairs:
- [FL_foot, FR_foot]
- [RL_foot, RR_foot]
nominal_pose: {FL_hip_joint: 0.068, FL_thigh_joint: 0.785, FL_calf_joint: -1.44, FR_hip_joint: -0.068,
  FR_thigh_joint: 0.785, FR_calf_joint: -1.44, RL_hip_joint: 0.068, RL_thigh_joint: 0.785, RL_calf_joint: -1.44,
  RR_hip_joint: -0.068, RR_thigh_joint: 0.785, RR_calf_joint: -1.44}
nominal_height: 0.342216
locked: {}
termination: {kind: trunk_contact}
can_stand: true
stand_note: 'holds the nominal pose in urma check''s 10 s hold (PD + feed-forward: height 100%..100% of
  nominal, tilt <= 0.0068 rad)'
repairs: []
notes: ['7 DAE visual mesh file(s) converted to STL for rendering (cached outside the robot folder), material
    colours per file: base.dae (5), hip.dae (2), thigh.dae (2), calf.dae (2), foot.dae (1), thigh_mirror.dae
    (2), calf_mirror.dae (2)']
