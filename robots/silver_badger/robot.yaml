name: silver_badger
display_name: MAB Robotics Silver Badger
morphology: quadruped
held_out: false
source: {file: sources/silver_badger.xml, format: mjcf, pose: keyframe home, command: urma add-robot sources/silver_badger.xml
    --name silver_badger --no-foot-observations}
trunk: trunk
joints: [spine_pitch, FL_hip_abduction, FL_hip_flexion, FL_knee, FR_hip_abduction, FR_hip_flexion, FR_knee,
  RL_hip_abduction, RL_hip_flexion, RL_knee, RR_hip_abduction, RR_hip_flexion, RR_knee]
feet:
- {name: FL_foot, body: FL_shank, geom: FL_foot}
- {name: FR_foot, body: FR_shank, geom: FR_foot}
- {name: RL_foot, body: RL_shank, geom: RL_foot}
- {name: RR_foot, body: RR_shank, geom: RR_foot}
foot_observations: false
symmetry_pairs:
- [FL_foot, FR_foot]
- [RL_foot, RR_foot]
nominal_pose: {spine_pitch: 0.0, FL_hip_abduction: 0.0, FL_hip_flexion: 0.4, FL_knee: -0.8, FR_hip_abduction: 0.0,
  FR_hip_flexion: 0.4, FR_knee: -0.8, RL_hip_abduction: 0.0, RL_hip_flexion: -0.4, RL_knee: 0.8, RR_hip_abduction: 0.0,
  RR_hip_flexion: -0.4, RR_knee: 0.8}
nominal_height: 0.448688
locked: {}
termination: {kind: trunk_contact}
can_stand: true
stand_note: 'holds the nominal pose in urma check''s 10 s hold (PD + feed-forward: height 100%..100% of
  nominal, tilt <= 0.0008 rad)'
repairs: []
notes: []
