name: bolt
display_name: bolt
morphology: biped
held_out: false
source: {file: 'package://bolt_description/robots/bolt.urdf', format: urdf, pose: 'package://bolt_description/srdf/bolt.srdf#standing
    + hip pitch +0.0712 rad (CoM over the support)', command: 'urma add-robot package://bolt_description/robots/bolt.urdf
    --name bolt'}
trunk: base_link
joints: [FL_HAA, FL_HFE, FL_KFE, FR_HAA, FR_HFE, FR_KFE]
feet:
- {name: FL_FOOT, body: FL_LOWER_LEG, geom: FL_FOOT}
- {name: FR_FOOT, body: FR_LOWER_LEG, geom: FR_FOOT}
foot_observations: true
symmetry_pairs:
- [FL_FOOT, FR_FOOT]
nominal_pose: {FL_HAA: -0.3, FL_HFE: 0.856598, FL_KFE: -1.5708, FR_HAA: 0.3, FR_HFE: 0.856598, FR_KFE: -1.5708}
nominal_height: 0.348098
locked: {}
termination: {kind: height, min_height: 0.174}
can_stand: false
stand_note: fails urma check's 10 s hold (trunk sank to 24% of nominal height (below 90% from t=4.41 s));
  point feet cannot balance statically
repairs: []
notes: ['nominal pose: FL_HFE, FR_HFE turned by +0.0712 rad to put the centre of mass over the point-foot
    support (19.0 mm outside before, 0.0 mm after)']
