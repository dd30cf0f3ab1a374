#!/usr/bin/env bash
# Rebuild the whole registry: robots from the example-robot-data package and from sources/.
# Usage: scripts/build_registry.sh [extra add-robot options, e.g. --out DIR]
# Each line is exactly the command stored in the robot's robot.yaml (source.command).
set -euo pipefail
cd "$(dirname "$0")/.."  # sources/ paths are relative to the repository root
OPTS=("--force" "$@")
urma add-robot package://a1_description/urdf/a1.urdf --name unitree_a1 "${OPTS[@]}"
urma add-robot package://go1_description/urdf/go1.urdf --name unitree_go1 "${OPTS[@]}"
urma add-robot package://go2_description/urdf/go2.urdf --name unitree_go2 "${OPTS[@]}"
urma add-robot package://b1_description/urdf/b1.urdf --name unitree_b1 "${OPTS[@]}"
urma add-robot package://anymal_b_simple_description/robots/anymal.urdf --name anymal_b "${OPTS[@]}"
urma add-robot package://anymal_c_simple_description/urdf/anymal.urdf --name anymal_c "${OPTS[@]}"
urma add-robot package://solo_description/robots/solo12.urdf --name solo12 "${OPTS[@]}"
urma add-robot package://hyq_description/robots/hyq_no_sensors.urdf --name hyq "${OPTS[@]}"
urma add-robot package://bolt_description/robots/bolt.urdf --name bolt "${OPTS[@]}"
# Talos: 32 joints in talos_reduced; the paper's 24 = legs 12 + torso 2 + arms 2 x 5 (head, grippers, wrists locked)
urma add-robot package://talos_data/robots/talos_reduced.urdf --name talos --fix 'head_*,gripper_*,arm_*_6_joint,arm_*_7_joint' "${OPTS[@]}"
# G1: 29 dof; the paper's 23 = Unitree's 23-dof layout (waist roll/pitch and wrist pitch/yaw locked)
urma add-robot package://g1_description/urdf/g1_29dof_rev_1_0.urdf --name unitree_g1 --fix 'waist_roll_joint,waist_pitch_joint,*_wrist_pitch_joint,*_wrist_yaw_joint' "${OPTS[@]}"
# Romeo: head, neck, wrists, hands and fingers locked (21 joints left)
urma add-robot package://romeo_description/urdf/romeo.urdf --name romeo --fix 'Neck*,Head*,*Wrist*,?Hand,?Finger*,?Thumb*' "${OPTS[@]}"
# iCub: head/neck and wrists locked (23 joints left); this URDF has no eye or finger joints
urma add-robot package://icub_description/robots/icub.urdf --name icub --fix 'neck_*,*_wrist_*' "${OPTS[@]}"
# Simple humanoid (example-robot-data): the 5th humanoid. Its SRDF half_sitting lies outside the URDF's
# joint ranges, so sources/simple_humanoid.srdf gives an upright pose; the waist pitch (30 N m cannot
# hold the upper body) and the wrists are locked (22 joints left); the pelvis link BODY carries a 1 m
# test cylinder and box (for a Pinocchio collision test), dropped with --no-collision
urma add-robot package://simple_humanoid_description/urdf/simple_humanoid.urdf --name simple_humanoid --srdf sources/simple_humanoid.srdf --fix 'WAIST_P,*_WRIST_*' --no-collision BODY "${OPTS[@]}"
# The paper's robots no package ships (sources/README.md); MJCF keyframe "home" = nominal pose
urma add-robot sources/silver_badger.xml --name silver_badger --no-foot-observations "${OPTS[@]}"
urma add-robot sources/hexapod.xml --name hexapod "${OPTS[@]}"
urma add-robot sources/honey_badger.xml --name honey_badger --held-out "${OPTS[@]}"
