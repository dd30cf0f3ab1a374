name: bolt
display_name: bolt
morphology: biped
held_out: false
source: {file: 'package://bolt_description/robots/bolt.urdf', format: urdf, pose: 'package://bolt_description/srdf/bolt.srdf#standing',
  command: 'urma add-robot package://bolt_description/robots/bolt.urdf --name bolt'}
trunk: base_link
joints: [FL_HAA, FL_HFE, FL_KFE, FR_HAA, FR_HFE, FR_KFE]
feet:
- {name: FL_FOOT, body: FL_LOWER_LEG, geom: FL_FOOT}
- {name: FR_FOOT, body: FR_LOWER_LEG, geom: FR_FOOT}
foot_observations: true
symmetry_pairs:
- [FL_FOOT, FR_FOOT]
nominal_pose: {FL_HAA: -0.3, FL_HFE: 0.785398, FL_KFE: -1.5708, FR_HAA: 0.3, FR_HFE: 0.785398, FR_KFE: -1.5708}
nominal_height: 0.348838
locked: {}
termination: {kind: height, min_height: 0.1744}
can_stand: false
stand_note: falls under PD at the nominal pose within 1 s (height 0.0947 of 0.3488 m, tilt 124.17 deg);
  point feet cannot balance statically
repairs: []
notes: []
