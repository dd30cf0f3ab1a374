name: anymal_c
display_name: ANYbotics ANYmal C
morphology: quadruped
held_out: false
source: {file: 'package://anymal_c_simple_description/urdf/anymal.urdf', format: urdf, pose: 'package://anymal_c_simple_description/srdf/anymal.srdf#standing',
  command: 'urma add-robot package://anymal_c_simple_description/urdf/anymal.urdf --name anymal_c'}
trunk: base_inertia
joints: [LF_HAA, LF_HFE, LF_KFE, RF_HAA, RF_HFE, RF_KFE, LH_HAA, LH_HFE, LH_KFE, RH_HAA, RH_HFE, RH_KFE]
feet:
- {name: LF_FOOT, body: LF_SHANK, geom: LF_FOOT}
- {name: RF_FOOT, body: RF_SHANK, geom: RF_FOOT}
- {name: LH_FOOT, body: LH_SHANK, geom: LH_FOOT}
- {name: RH_FOOT, body: RH_SHANK, geom: RH_FOOT}
foot_observations: true
symmetry_pairs:
- [LF_FOOT, RF_FOOT]
- [LH_FOOT, RH_FOOT]
nominal_pose: {LF_HAA: -0.1, LF_HFE: 0.7, LF_KFE: -1.0, RF_HAA: 0.1, RF_HFE: 0.7, RF_KFE: -1.0, LH_HAA: -0.1,
  LH_HFE: -0.7, LH_KFE: 1.0, RH_HAA: 0.1, RH_HFE: -0.7, RH_KFE: 1.0}
nominal_height: 0.539104
locked: {}
termination: {kind: trunk_contact}
can_stand: true
stand_note: 'holds the nominal pose in urma check''s 10 s hold (PD + feed-forward: height 100%..100% of
  nominal, tilt <= 0.0001 rad)'
repairs: []
notes: ['19 DAE visual mesh file(s) converted to STL for rendering (cached outside the robot folder),
    material colours per file: base.dae (6), top_shell.dae (1), bottom_shell.dae (1), remote.dae (1),
    handle.dae (1), face.dae (1), depth_camera.dae (1), wide_angle_camera.dae (1), battery.dae (1), lidar_cage.dae
    (1), lidar.dae (1), drive.dae (1), hip_l.dae (1), thigh.dae (1), shank_l.dae (1), foot.dae (1), hip_r.dae
    (1), shank_r.dae (1), hatch.dae (1)']
