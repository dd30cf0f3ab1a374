name: romeo
display_name: romeo
morphology: humanoid
held_out: false
source: {file: 'package://romeo_description/urdf/romeo.urdf', format: urdf, pose: 'package://romeo_description/srdf/romeo.srdf#half_sitting',
  command: 'urma add-robot package://romeo_description/urdf/romeo.urdf --name romeo --fix ''Neck*,Head*,*Wrist*,?Hand,?Finger*,?Thumb*'''}
trunk: body
joints: [LHipYaw, LHipRoll, LHipPitch, LKneePitch, LAnklePitch, LAnkleRoll, RHipYaw, RHipRoll, RHipPitch,
  RKneePitch, RAnklePitch, RAnkleRoll, TrunkYaw, LShoulderPitch, LShoulderYaw, LElbowRoll, LElbowYaw,
  RShoulderPitch, RShoulderYaw, RElbowRoll, RElbowYaw]
feet:
- {name: l_sole, body: l_ankle, geom: l_sole}
- {name: r_sole, body: r_ankle, geom: r_sole}
foot_observations: true
symmetry_pairs:
- [l_sole, r_sole]
nominal_pose: {LHipYaw: 0.0, LHipRoll: 0.0, LHipPitch: -0.349066, LKneePitch: 0.698132, LAnklePitch: -0.349066,
  LAnkleRoll: 0.0, RHipYaw: 0.0, RHipRoll: 0.0, RHipPitch: -0.349066, RKneePitch: 0.698132, RAnklePitch: -0.349066,
  RAnkleRoll: 0.0, TrunkYaw: 0.0, LShoulderPitch: 1.5, LShoulderYaw: 0.6, LElbowRoll: -0.5, LElbowYaw: -1.05,
  RShoulderPitch: 1.5, RShoulderYaw: -0.6, RElbowRoll: 0.5, RElbowYaw: 1.05}
nominal_height: 0.840732
locked: {NeckYaw: 0.0, NeckPitch: 0.0, HeadPitch: 0.0, HeadRoll: 0.0, LWristRoll: -0.4, LWristYaw: -0.3,
  LWristPitch: -0.2, RWristRoll: -0.4, RWristYaw: -0.3, RWristPitch: -0.2, LHand: 0.0, RHand: 0.0, LFinger12: 0.0,
  LFinger13: 0.0, LFinger21: 0.0, LFinger22: 0.0, LFinger23: 0.0, LFinger31: 0.0, LFinger32: 0.0, LFinger33: 0.0,
  LThumb1: 0.0, LThumb2: 0.0, LThumb3: 0.0, RFinger12: 0.0, RFinger13: 0.0, RFinger21: 0.0, RFinger22: 0.0,
  RFinger23: 0.0, RFinger31: 0.0, RFinger32: 0.0, RFinger33: 0.0, RThumb1: 0.0, RThumb2: 0.0, RThumb3: 0.0}
termination: {kind: height, min_height: 0.4204}
can_stand: true
stand_note: 'holds the nominal pose in urma check''s 10 s hold (PD + feed-forward: height 98%..100% of
  nominal, tilt <= 0.179 rad) with kp x2'
repairs: []
notes: ['24 DAE visual mesh file(s) converted to STL for rendering (cached outside the robot folder),
    material colours per file: NeckPitch.dae (1), HeadRoll.dae (3), LHipPitch.dae (2), LKneePitch.dae
    (2), LAnkleRoll.dae (2), RHipPitch.dae (2), RKneePitch.dae (2), RAnkleRoll.dae (2), Torso.dae (1),
    TrunkYaw.dae (3), LShoulderYaw.dae (2), LElbowYaw.dae (2), LWristRoll.dae (1), LWristYaw.dae (1),
    LWristPitch.dae (1), RShoulderYaw.dae (2), RElbowYaw.dae (2), RWristRoll.dae (1), RWristYaw.dae (1),
    RWristPitch.dae (1), Phalax.dae (1), PhalaxEnd.dae (1), LThumb.dae (1), RThumb.dae (1)', 'kp raised
    from 49.7231 to 90.9767 (kd 1.105 -> 2.0218): the nominal stance needs up to 13.6 N m, static sag
    <= 0.15 rad', kp raised x2 to 181.953 (kd 4.0436) so that urma check's hold passes]
