name: hexapod
display_name: Custom Hexapod
morphology: hexapod
held_out: false
source: {file: sources/hexapod.xml, format: mjcf, pose: keyframe home, command: urma add-robot sources/hexapod.xml
    --name hexapod}
trunk: trunk
joints: [LF_coxa_yaw, LF_femur_pitch, LF_tibia_pitch, LM_coxa_yaw, LM_femur_pitch, LM_tibia_pitch, LR_coxa_yaw,
  LR_femur_pitch, LR_tibia_pitch, RF_coxa_yaw, RF_femur_pitch, RF_tibia_pitch, RM_coxa_yaw, RM_femur_pitch,
  RM_tibia_pitch, RR_coxa_yaw, RR_femur_pitch, RR_tibia_pitch]
feet:
- {name: LF_foot, body: LF_tibia, geom: LF_foot}
- {name: LM_foot, body: LM_tibia, geom: LM_foot}
- {name: LR_foot, body: LR_tibia, geom: LR_foot}
- {name: RF_foot, body: RF_tibia, geom: RF_foot}
- {name: RM_foot, body: RM_tibia, geom: RM_foot}
- {name: RR_foot, body: RR_tibia, geom: RR_foot}
foot_observations: true
symmetry_pairs:
- [LF_foot, RF_foot]
- [LM_foot, RM_foot]
- [LR_foot, RR_foot]
nominal_pose: {LF_coxa_yaw: 0.0, LF_femur_pitch: 0.2, LF_tibia_pitch: -0.2, LM_coxa_yaw: 0.0, LM_femur_pitch: 0.2,
  LM_tibia_pitch: -0.2, LR_coxa_yaw: 0.0, LR_femur_pitch: 0.2, LR_tibia_pitch: -0.2, RF_coxa_yaw: 0.0,
  RF_femur_pitch: 0.2, RF_tibia_pitch: -0.2, RM_coxa_yaw: 0.0, RM_femur_pitch: 0.2, RM_tibia_pitch: -0.2,
  RR_coxa_yaw: 0.0, RR_femur_pitch: 0.2, RR_tibia_pitch: -0.2}
nominal_height: 0.165186
locked: {}
termination: {kind: trunk_contact}
can_stand: true
stand_note: 'holds the nominal pose in urma check''s 10 s hold (PD + feed-forward: height 100%..100% of
  nominal, tilt <= 0 rad)'
repairs: []
notes: []
