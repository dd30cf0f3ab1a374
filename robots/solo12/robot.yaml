name: solo12
display_name: solo12
morphology: quadruped
held_out: false
source: {file: 'package://solo_description/robots/solo12.urdf', format: urdf, pose: 'package://solo_description/srdf/solo.srdf#standing',
  command: 'urma add-robot package://solo_description/robots/solo12.urdf --name solo12'}
trunk: base_link
joints: [FL_HAA, FL_HFE, FL_KFE, FR_HAA, FR_HFE, FR_KFE, HL_HAA, HL_HFE, HL_KFE, HR_HAA, HR_HFE, HR_KFE]
feet:
- {name: FL_FOOT, body: FL_LOWER_LEG, geom: FL_FOOT}
- {name: FR_FOOT, body: FR_LOWER_LEG, geom: FR_FOOT}
- {name: HL_FOOT, body: HL_LOWER_LEG, geom: HL_FOOT}
- {name: HR_FOOT, body: HR_LOWER_LEG, geom: HR_FOOT}
foot_observations: true
symmetry_pairs:
- [FL_FOOT, FR_FOOT]
- [HL_FOOT, HR_FOOT]
nominal_pose: {FL_HAA: 0.1, FL_HFE: 0.8, FL_KFE: -1.6, FR_HAA: -0.1, FR_HFE: 0.8, FR_KFE: -1.6, HL_HAA: 0.1,
  HL_HFE: -0.8, HL_KFE: 1.6, HR_HAA: -0.1, HR_HFE: -0.8, HR_KFE: 1.6}
nominal_height: 0.239228
locked: {}
termination: {kind: trunk_contact}
can_stand: true
stand_note: 'holds the nominal pose in urma check''s 10 s hold (PD + feed-forward: height 100%..100% of
  nominal, tilt <= 0 rad)'
repairs: []
notes: []
