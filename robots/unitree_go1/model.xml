<mujoco model="unitree_go1">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <asset>
    <mesh name="trunk" file="package://go1_description/meshes/trunk.dae" inertia="shell" />
    <mesh name="depthCamera" file="package://go1_description/meshes/depthCamera.dae" inertia="shell" />
    <mesh name="ultraSound" file="package://go1_description/meshes/ultraSound.dae" inertia="shell" />
    <mesh name="hip" file="package://go1_description/meshes/hip.dae" inertia="shell" />
    <mesh name="thigh_mirror" file="package://go1_description/meshes/thigh_mirror.dae" inertia="shell" />
    <mesh name="calf" file="package://go1_description/meshes/calf.dae" inertia="shell" />
    <mesh name="thigh" file="package://go1_description/meshes/thigh.dae" inertia="shell" />
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="base" pos="0 0 0.273826">
      <freejoint name="root" />
      <inertial pos="0.0208662 0.00185967 -0.000469179" mass="5.56108" diaginertia="0.0181511 0.0680052 0.0774351" quat="0.999992 0.00209996 -0.00244242 0.00247513" />
      <geom type="box" size="0.1881 0.04675 0.057" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.0005 0.0005 0.0005" pos="-0.01592 -0.06659 -0.00617" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.035 0.035 0.01" pos="0.11215 -0.04675 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.035 0.035 0.01" pos="0.11215 0.04675 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.035 0.035 0.01" pos="-0.11215 -0.04675 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.035 0.035 0.01" pos="-0.11215 0.04675 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.0005 0.0005 0.0005" pos="0.2785 0.0125 0.0167" quat="0 1 0 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.0005 0.0005 0.0005" pos="0.2522 0.0125 -0.0436" quat="0 0.707107 0 -0.707107" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.0005 0.0005 0.0005" pos="-0.066 0.082 -0.0176" quat="0.0922962 0.701057 0.701057 -0.0922962" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.0005 0.0005 0.0005" pos="-0.041 -0.082 -0.0176" quat="0.0922962 -0.701057 0.701057 0.0922962" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.0005 0.0005 0.0005" pos="-0.0825 0.0125 -0.04365" quat="0 0.707107 0 -0.707107" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.0005 0.0005 0.0005" pos="-0.0535 0.0826 0.00868" quat="0.701057 -0.0922962 0.0922962 0.701057" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.0005 0.0005 0.0005" pos="-0.0535 -0.0826 0.00868" quat="0.701057 0.0922962 0.0922962 -0.701057" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.0005 0.0005 0.0005" pos="0.2747 0 -0.0088" contype="0" conaffinity="1" group="3" />
      <geom type="mesh" mesh="trunk" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="depthCamera" pos="0.2785 0.0125 0.0167" quat="0 1 0 0" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="depthCamera" pos="0.2522 0.0125 -0.0436" quat="0 0.707107 0 -0.707107" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="depthCamera" pos="-0.066 0.082 -0.0176" quat="0.0922962 0.701057 0.701057 -0.0922962" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="depthCamera" pos="-0.041 -0.082 -0.0176" quat="0.0922962 -0.701057 0.701057 0.0922962" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="depthCamera" pos="-0.0825 0.0125 -0.04365" quat="0 0.707107 0 -0.707107" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="ultraSound" pos="-0.0535 0.0826 0.00868" quat="0.701057 -0.0922962 0.0922962 0.701057" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="ultraSound" pos="-0.0535 -0.0826 0.00868" quat="0.701057 0.0922962 0.0922962 -0.701057" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="ultraSound" pos="0.2747 0 -0.0088" contype="0" conaffinity="0" group="2" mass="0" />
      <body name="FR_hip" pos="0.1881 -0.04675 0">
        <inertial pos="-0.0049166 0.00762615 -8.865e-05" mass="0.68" diaginertia="0.000398719 0.000468438 0.000734064" quat="0.708781 0.705028 -0.00870761 -0.0221174" />
        <joint name="FR_hip_joint" type="hinge" axis="1 0 0" range="-0.863 0.863" armature="0.01" damping="0.01" frictionloss="0.2" />
        <geom type="box" size="0.046 0.046 0.02" pos="0 -0.08 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.035 0.035 0.01" pos="0 0.00015 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip" quat="0 1 0 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="FR_thigh" pos="0 -0.08 0">
          <inertial pos="-0.00304722 0.019315 -0.0305004" mass="1.009" diaginertia="0.000709268 0.00460903 0.00478717" quat="0.513466 -0.516147 -0.551977 -0.406528" />
          <joint name="FR_thigh_joint" type="hinge" axis="0 1 0" range="-0.686 4.501" armature="0.01" damping="0.01" frictionloss="0.2" />
          <geom type="box" size="0.1065 0.01225 0.017" pos="0 0 -0.1065" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.035 0.035 0.01" pos="0 0.03235 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh_mirror" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="FR_calf" pos="0 0 -0.213">
            <inertial pos="0.00429862 0.000976676 -0.146197" mass="0.195862" diaginertia="3.58428e-05 0.00148468 0.00149767" quat="0.513478 -0.492399 -0.508422 -0.485171" />
            <joint name="FR_calf_joint" type="hinge" axis="0 1 0" range="-2.818 -0.888" armature="0.01" damping="0.01" frictionloss="0.2" />
            <geom type="box" size="0.1065 0.008 0.008" pos="0 0 -0.1065" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="FR_foot" type="sphere" size="0.02" pos="0 0 -0.213" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="FL_hip" pos="0.1881 0.04675 0">
        <inertial pos="-0.0049166 -0.00762615 -8.865e-05" mass="0.68" diaginertia="0.000398719 0.000468438 0.000734064" quat="0.705028 0.708781 0.0221174 0.00870761" />
        <joint name="FL_hip_joint" type="hinge" axis="1 0 0" range="-0.863 0.863" armature="0.01" damping="0.01" frictionloss="0.2" />
        <geom type="box" size="0.046 0.046 0.02" pos="0 0.08 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.035 0.035 0.01" pos="0 -0.00015 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="FL_thigh" pos="0 0.08 0">
          <inertial pos="-0.00304722 -0.019315 -0.0305004" mass="1.009" diaginertia="0.000709268 0.00460903 0.00478717" quat="0.516147 -0.513466 -0.406528 -0.551977" />
          <joint name="FL_thigh_joint" type="hinge" axis="0 1 0" range="-0.686 4.501" armature="0.01" damping="0.01" frictionloss="0.2" />
          <geom type="box" size="0.1065 0.01225 0.017" pos="0 0 -0.1065" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.035 0.035 0.01" pos="0 -0.03235 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="FL_calf" pos="0 0 -0.213">
            <inertial pos="0.00429862 0.000976676 -0.146197" mass="0.195862" diaginertia="3.58428e-05 0.00148468 0.00149767" quat="0.513478 -0.492399 -0.508422 -0.485171" />
            <joint name="FL_calf_joint" type="hinge" axis="0 1 0" range="-2.818 -0.888" armature="0.01" damping="0.01" frictionloss="0.2" />
            <geom type="box" size="0.1065 0.008 0.008" pos="0 0 -0.1065" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="FL_foot" type="sphere" size="0.02" pos="0 0 -0.213" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="RR_hip" pos="-0.1881 -0.04675 0">
        <inertial pos="0.0049166 0.00762615 -8.865e-05" mass="0.68" diaginertia="0.000398719 0.000468438 0.000734064" quat="0.708781 0.705028 0.00870761 0.0221174" />
        <joint name="RR_hip_joint" type="hinge" axis="1 0 0" range="-0.863 0.863" armature="0.01" damping="0.01" frictionloss="0.2" />
        <geom type="box" size="0.046 0.046 0.02" pos="0 -0.08 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.035 0.035 0.01" pos="0 0.00015 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip" quat="0 0 0 -1" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="RR_thigh" pos="0 -0.08 0">
          <inertial pos="-0.00304722 0.019315 -0.0305004" mass="1.009" diaginertia="0.000709268 0.00460903 0.00478717" quat="0.513466 -0.516147 -0.551977 -0.406528" />
          <joint name="RR_thigh_joint" type="hinge" axis="0 1 0" range="-0.686 4.501" armature="0.01" damping="0.01" frictionloss="0.2" />
          <geom type="box" size="0.1065 0.01225 0.017" pos="0 0 -0.1065" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.035 0.035 0.01" pos="0 0.03235 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh_mirror" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="RR_calf" pos="0 0 -0.213">
            <inertial pos="0.00429862 0.000976676 -0.146197" mass="0.195862" diaginertia="3.58428e-05 0.00148468 0.00149767" quat="0.513478 -0.492399 -0.508422 -0.485171" />
            <joint name="RR_calf_joint" type="hinge" axis="0 1 0" range="-2.818 -0.888" armature="0.01" damping="0.01" frictionloss="0.2" />
            <geom type="box" size="0.1065 0.008 0.008" pos="0 0 -0.1065" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="RR_foot" type="sphere" size="0.02" pos="0 0 -0.213" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="RL_hip" pos="-0.1881 0.04675 0">
        <inertial pos="0.0049166 -0.00762615 -8.865e-05" mass="0.68" diaginertia="0.000398719 0.000468438 0.000734064" quat="0.705028 0.708781 -0.0221174 -0.00870761" />
        <joint name="RL_hip_joint" type="hinge" axis="1 0 0" range="-0.863 0.863" armature="0.01" damping="0.01" frictionloss="0.2" />
        <geom type="box" size="0.046 0.046 0.02" pos="0 0.08 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.035 0.035 0.01" pos="0 -0.00015 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip" quat="0 0 1 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="RL_thigh" pos="0 0.08 0">
          <inertial pos="-0.00304722 -0.019315 -0.0305004" mass="1.009" diaginertia="0.000709268 0.00460903 0.00478717" quat="0.516147 -0.513466 -0.406528 -0.551977" />
          <joint name="RL_thigh_joint" type="hinge" axis="0 1 0" range="-0.686 4.501" armature="0.01" damping="0.01" frictionloss="0.2" />
          <geom type="box" size="0.1065 0.01225 0.017" pos="0 0 -0.1065" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.035 0.035 0.01" pos="0 -0.03235 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="RL_calf" pos="0 0 -0.213">
            <inertial pos="0.00429862 0.000976676 -0.146197" mass="0.195862" diaginertia="3.58428e-05 0.00148468 0.00149767" quat="0.513478 -0.492399 -0.508422 -0.485171" />
            <joint name="RL_calf_joint" type="hinge" axis="0 1 0" range="-2.818 -0.888" armature="0.01" damping="0.01" frictionloss="0.2" />
            <geom type="box" size="0.1065 0.008 0.008" pos="0 0 -0.1065" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="RL_foot" type="sphere" size="0.02" pos="0 0 -0.213" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="FR_hip_joint" joint="FR_hip_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-0.863 0.863" />
    <position name="FR_thigh_joint" joint="FR_thigh_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-0.686 4.501" />
    <position name="FR_calf_joint" joint="FR_calf_joint" kp="20" kv="0.5" forcerange="-35.55 35.55" ctrlrange="-2.818 -0.888" />
    <position name="FL_hip_joint" joint="FL_hip_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-0.863 0.863" />
    <position name="FL_thigh_joint" joint="FL_thigh_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-0.686 4.501" />
    <position name="FL_calf_joint" joint="FL_calf_joint" kp="20" kv="0.5" forcerange="-35.55 35.55" ctrlrange="-2.818 -0.888" />
    <position name="RR_hip_joint" joint="RR_hip_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-0.863 0.863" />
    <position name="RR_thigh_joint" joint="RR_thigh_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-0.686 4.501" />
    <position name="RR_calf_joint" joint="RR_calf_joint" kp="20" kv="0.5" forcerange="-35.55 35.55" ctrlrange="-2.818 -0.888" />
    <position name="RL_hip_joint" joint="RL_hip_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-0.863 0.863" />
    <position name="RL_thigh_joint" joint="RL_thigh_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-0.686 4.501" />
    <position name="RL_calf_joint" joint="RL_calf_joint" kp="20" kv="0.5" forcerange="-35.55 35.55" ctrlrange="-2.818 -0.888" />
  </actuator>
</mujoco>
