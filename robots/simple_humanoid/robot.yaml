name: simple_humanoid
display_name: simple_humanoid
morphology: humanoid
held_out: false
source: {file: 'package://simple_humanoid_description/urdf/simple_humanoid.urdf', format: urdf, pose: simple_humanoid.srdf#standing
    + hip pitch -0.0641 rad (CoM over the support), command: 'urma add-robot package://simple_humanoid_description/urdf/simple_humanoid.urdf
    --name simple_humanoid --srdf sources/simple_humanoid.srdf --fix ''WAIST_P,*_WRIST_*'' --no-collision
    BODY'}
trunk: BODY
joints: [RLEG_HIP_R, RLEG_HIP_P, RLEG_HIP_Y, RLEG_KNEE, RLEG_ANKLE_P, RLEG_ANKLE_R, LLEG_HIP_R, LLEG_HIP_P,
  LLEG_HIP_Y, LLEG_KNEE, LLEG_ANKLE_P, LLEG_ANKLE_R, WAIST_R, CHEST, RARM_SHOULDER_P, RARM_SHOULDER_R,
  RARM_SHOULDER_Y, RARM_ELBOW, LARM_SHOULDER_P, LARM_SHOULDER_R, LARM_SHOULDER_Y, LARM_ELBOW]
feet:
- {name: r_ankle, body: r_ankle, geom: r_ankle}
- {name: l_ankle, body: l_ankle, geom: l_ankle}
foot_observations: true
symmetry_pairs:
- [l_ankle, r_ankle]
nominal_pose: {RLEG_HIP_R: 0.0, RLEG_HIP_P: -0.0641, RLEG_HIP_Y: 0.0, RLEG_KNEE: 0.0, RLEG_ANKLE_P: 0.1,
  RLEG_ANKLE_R: 0.0, LLEG_HIP_R: 0.0, LLEG_HIP_P: -0.0641, LLEG_HIP_Y: 0.0, LLEG_KNEE: 0.0, LLEG_ANKLE_P: 0.1,
  LLEG_ANKLE_R: 0.0, WAIST_R: 0.0, CHEST: 0.0, RARM_SHOULDER_P: 0.0, RARM_SHOULDER_R: 0.2, RARM_SHOULDER_Y: 0.0,
  RARM_ELBOW: -0.3, LARM_SHOULDER_P: 0.0, LARM_SHOULDER_R: 0.2, LARM_SHOULDER_Y: 0.0, LARM_ELBOW: 0.0}
nominal_height: 0.678244
locked: {RARM_WRIST_Y: 0.0, RARM_WRIST_P: 0.0, RARM_WRIST_R: 0.0, LARM_WRIST_Y: 0.0, LARM_WRIST_P: 0.0,
  LARM_WRIST_R: 0.0, WAIST_P: 0.0}
termination: {kind: height, min_height: 0.3391}
can_stand: false
stand_note: fails urma check's 10 s hold (trunk sank to 7% of nominal height (below 90% from t=3.83 s));
  point feet cannot balance statically
repairs: []
notes: ['the source has no collision geometry: capsules along the links (skeleton) used', 'link ''BODY'':
    2 collision shape(s) dropped (--no-collision)', 'nominal pose: RLEG_HIP_P, LLEG_HIP_P turned by -0.0641
    rad to put the centre of mass over the point-foot support (32.1 mm outside before, 0.0 mm after)',
  'kp raised from 64.286 to 137.32 (kd 1.4286 -> 3.0516): the nominal stance needs up to 20.6 N m, static
    sag <= 0.15 rad']
