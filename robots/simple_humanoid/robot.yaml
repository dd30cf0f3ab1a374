name: simple_humanoid
display_name: simple_humanoid
morphology: humanoid
held_out: false
source: {file: 'package://simple_humanoid_description/urdf/simple_humanoid.urdf', format: urdf, pose: 'package://simple_humanoid_description/srdf/simple_humanoid.srdf#half_sitting
    + hip pitch -0.0698 rad (CoM over the support)', command: 'urma add-robot package://simple_humanoid_description/urdf/simple_humanoid.urdf
    --name simple_humanoid'}
trunk: BODY
joints: [RLEG_HIP_R, RLEG_HIP_P, RLEG_HIP_Y, RLEG_KNEE, RLEG_ANKLE_P, RLEG_ANKLE_R, LLEG_HIP_R, LLEG_HIP_P,
  LLEG_HIP_Y, LLEG_KNEE, LLEG_ANKLE_P, LLEG_ANKLE_R, WAIST_P, WAIST_R, CHEST, RARM_SHOULDER_P, RARM_SHOULDER_R,
  RARM_SHOULDER_Y, RARM_ELBOW, RARM_WRIST_Y, RARM_WRIST_P, RARM_WRIST_R, LARM_SHOULDER_P, LARM_SHOULDER_R,
  LARM_SHOULDER_Y, LARM_ELBOW, LARM_WRIST_Y, LARM_WRIST_P, LARM_WRIST_R]
feet:
- {name: r_ankle, body: r_ankle, geom: r_ankle}
- {name: l_ankle, body: l_ankle, geom: l_ankle}
foot_observations: true
symmetry_pairs: []
nominal_pose: {RLEG_HIP_R: 0.0, RLEG_HIP_P: -0.523586, RLEG_HIP_Y: 0.0, RLEG_KNEE: 0.872665, RLEG_ANKLE_P: 0.0,
  RLEG_ANKLE_R: 0.0, LLEG_HIP_R: 0.0, LLEG_HIP_P: -0.349066, LLEG_HIP_Y: 0.0, LLEG_KNEE: 0.7, LLEG_ANKLE_P: 0.0,
  LLEG_ANKLE_R: 0.0, WAIST_P: 0.0, WAIST_R: 0.0, CHEST: 0.0, RARM_SHOULDER_P: -0.17453, RARM_SHOULDER_R: 0.261799,
  RARM_SHOULDER_Y: 0.0, RARM_ELBOW: -0.523599, RARM_WRIST_Y: 0.0, RARM_WRIST_P: 0.0, RARM_WRIST_R: 0.0,
  LARM_SHOULDER_P: 0.17453, LARM_SHOULDER_R: 0.261799, LARM_SHOULDER_Y: 0.0, LARM_ELBOW: -0.523599, LARM_WRIST_Y: 0.0,
  LARM_WRIST_P: 0.0, LARM_WRIST_R: 0.0}
nominal_height: 0.638453
locked: {}
termination: {kind: height, min_height: 0.3192}
can_stand: true
stand_note: holds the nominal pose for 1 s under PD (height 0.6228 of 0.6385 m, tilt 7.29 deg)
repairs: []
notes: ['nominal values of RLEG_ANKLE_P, LLEG_HIP_P, LLEG_KNEE, LLEG_ANKLE_P clipped into the joint range',
  'nominal pose: RLEG_HIP_P, LLEG_HIP_P turned by -0.0698 rad to put the centre of mass over the point-foot
    support (24.8 mm outside before, 9.7 mm after)', 'kp raised from 75.6715 to 375.13 (kd 1.8918 -> 9.3783):
    the nominal stance needs up to 56.3 N m, static sag <= 0.15 rad']
