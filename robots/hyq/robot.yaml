name: hyq
display_name: hyq
morphology: quadruped
held_out: false
source: {file: 'package://hyq_description/robots/hyq_no_sensors.urdf', format: urdf, pose: 'package://hyq_description/srdf/hyq.srdf#standing',
  command: 'urma add-robot package://hyq_description/robots/hyq_no_sensors.urdf --name hyq'}
trunk: base_link
joints: [lf_haa_joint, lf_hfe_joint, lf_kfe_joint, rf_haa_joint, rf_hfe_joint, rf_kfe_joint, lh_haa_joint,
  lh_hfe_joint, lh_kfe_joint, rh_haa_joint, rh_hfe_joint, rh_kfe_joint]
feet:
- {name: lf_foot, body: lf_lowerleg, geom: lf_foot}
- {name: rf_foot, body: rf_lowerleg, geom: rf_foot}
- {name: lh_foot, body: lh_lowerleg, geom: lh_foot}
- {name: rh_foot, body: rh_lowerleg, geom: rh_foot}
foot_observations: true
symmetry_pairs:
- [lf_foot, rf_foot]
- [lh_foot, rh_foot]
nominal_pose: {lf_haa_joint: -0.2, lf_hfe_joint: 0.75, lf_kfe_joint: -1.5, rf_haa_joint: -0.2, rf_hfe_joint: 0.75,
  rf_kfe_joint: -1.5, lh_haa_joint: -0.2, lh_hfe_joint: -0.75, lh_kfe_joint: 1.5, rh_haa_joint: -0.2,
  rh_hfe_joint: -0.75, rh_kfe_joint: 1.5}
nominal_height: 0.59926
locked: {}
termination: {kind: trunk_contact}
can_stand: true
stand_note: 'holds the nominal pose in urma check''s 10 s hold (PD + feed-forward: height 99%..101% of
  nominal, tilt <= 0.0047 rad)'
repairs: []
notes: ['4 DAE visual mesh file(s) converted to STL for rendering (cached outside the robot folder), material
    colours per file: trunk.dae (2), hipassembly.dae (1), upperleg.dae (1), lowerleg.dae (1)', 'kp raised
    from 93.199 to 373.248 (kd 2.33 -> 9.3313): the nominal stance needs up to 56 N m, static sag <= 0.15
    rad']
