<mujoco model="unitree_b1">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <asset>
    <mesh name="trunk" file="package://b1_description/meshes/trunk.dae" inertia="shell" />
    <mesh name="hip" file="package://b1_description/meshes/hip.dae" inertia="shell" />
    <mesh name="thigh_mirror" file="package://b1_description/meshes/thigh_mirror.dae" inertia="shell" />
    <mesh name="calf" file="package://b1_description/meshes/calf.dae" inertia="shell" />
    <mesh name="thigh" file="package://b1_description/meshes/thigh.dae" inertia="shell" />
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="base" pos="0 0 0.527695">
      <freejoint name="root" />
      <inertial pos="0.00870935 0.0021737 0.00291991" mass="25.797" diaginertia="0.187708 0.787701 0.820613" quat="0.999747 -0.00383837 -0.0221323 0.00106851" />
      <geom type="box" size="0.3235 0.15 0.075" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.0005 0.0005 0.0005" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.05 0.05 0.01" pos="0.1955 -0.072 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.05 0.05 0.01" pos="0.1955 0.072 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.05 0.05 0.01" pos="-0.1955 -0.072 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.05 0.05 0.01" pos="-0.1955 0.072 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="mesh" mesh="trunk" contype="0" conaffinity="0" group="2" mass="0" />
      <body name="FR_hip" pos="0.3455 -0.072 0">
        <inertial pos="-0.018016 -0.00971213 9.67456e-05" mass="2.366" diaginertia="0.0045362 0.00664332 0.00980696" quat="0.707086 0.706604 -0.0198497 -0.0186056" />
        <joint name="FR_hip_joint" type="hinge" axis="1 0 0" range="-0.75 0.75" armature="0.01" />
        <geom type="box" size="0.09 0.09 0.02" pos="0 -0.12675 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.05 0.05 0.01" pos="0 -0.00935 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip" quat="0 1 0 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="FR_thigh" pos="0 -0.12675 0">
          <inertial pos="-0.000220117 0.0301731 -0.0507383" mass="4.2" diaginertia="0.00814802 0.0459334 0.0487177" quat="0.44766 -0.57496 -0.50117 -0.466743" />
          <joint name="FR_thigh_joint" type="hinge" axis="0 1 0" range="-1 3.5" armature="0.01" />
          <geom type="box" size="0.175 0.025 0.04" pos="0 0 -0.175" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.05 0.05 0.01" pos="0 0.0519 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh_mirror" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="FR_calf" pos="0 0 -0.35">
            <inertial pos="0.0049483 0 -0.210919" mass="0.907" diaginertia="0.000406131 0.0160695 0.0162164" quat="0.496487 -0.49667 -0.503291 -0.503505" />
            <joint name="FR_calf_joint" type="hinge" axis="0 1 0" range="-2.6 -0.6" armature="0.01" />
            <geom type="box" size="0.175 0.02 0.025" pos="0 0 -0.175" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="FR_foot" type="sphere" size="0.04" pos="0 0 -0.35" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="FL_hip" pos="0.3455 0.072 0">
        <inertial pos="-0.018016 0.00971213 9.67456e-05" mass="2.366" diaginertia="0.0045362 0.00664332 0.00980696" quat="0.706604 0.707086 0.0186056 0.0198497" />
        <joint name="FL_hip_joint" type="hinge" axis="1 0 0" range="-0.75 0.75" armature="0.01" />
        <geom type="box" size="0.09 0.09 0.02" pos="0 0.12675 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.05 0.05 0.01" pos="0 0.00935 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="FL_thigh" pos="0 0.12675 0">
          <inertial pos="-0.000220117 -0.0301731 -0.0507383" mass="4.2" diaginertia="0.00814802 0.0459334 0.0487177" quat="0.57496 -0.44766 -0.466743 -0.50117" />
          <joint name="FL_thigh_joint" type="hinge" axis="0 1 0" range="-1 3.5" armature="0.01" />
          <geom type="box" size="0.175 0.025 0.04" pos="0 0 -0.175" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.05 0.05 0.01" pos="0 -0.0519 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="FL_calf" pos="0 0 -0.35">
            <inertial pos="0.0049483 0 -0.210919" mass="0.907" diaginertia="0.000406131 0.0160695 0.0162164" quat="0.496487 -0.49667 -0.503291 -0.503505" />
            <joint name="FL_calf_joint" type="hinge" axis="0 1 0" range="-2.6 -0.6" armature="0.01" />
            <geom type="box" size="0.175 0.02 0.025" pos="0 0 -0.175" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="FL_foot" type="sphere" size="0.04" pos="0 0 -0.35" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="RR_hip" pos="-0.3455 -0.072 0">
        <inertial pos="0.018016 -0.00971213 9.67456e-05" mass="2.366" diaginertia="0.0045362 0.00664332 0.00980696" quat="0.707086 0.706604 0.0198497 0.0186056" />
        <joint name="RR_hip_joint" type="hinge" axis="1 0 0" range="-0.75 0.75" armature="0.01" />
        <geom type="box" size="0.09 0.09 0.02" pos="0 -0.12675 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.05 0.05 0.01" pos="0 -0.00935 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip" quat="0 0 0 -1" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="RR_thigh" pos="0 -0.12675 0">
          <inertial pos="-0.000220117 0.0301731 -0.0507383" mass="4.2" diaginertia="0.00814802 0.0459334 0.0487177" quat="0.44766 -0.57496 -0.50117 -0.466743" />
          <joint name="RR_thigh_joint" type="hinge" axis="0 1 0" range="-1 3.5" armature="0.01" />
          <geom type="box" size="0.175 0.025 0.04" pos="0 0 -0.175" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.05 0.05 0.01" pos="0 0.0519 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh_mirror" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="RR_calf" pos="0 0 -0.35">
            <inertial pos="0.0049483 0 -0.210919" mass="0.907" diaginertia="0.000406131 0.0160695 0.0162164" quat="0.496487 -0.49667 -0.503291 -0.503505" />
            <joint name="RR_calf_joint" type="hinge" axis="0 1 0" range="-2.6 -0.6" armature="0.01" />
            <geom type="box" size="0.175 0.02 0.025" pos="0 0 -0.175" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="RR_foot" type="sphere" size="0.04" pos="0 0 -0.35" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="RL_hip" pos="-0.3455 0.072 0">
        <inertial pos="0.018016 0.00971213 9.67456e-05" mass="2.366" diaginertia="0.0045362 0.00664332 0.00980696" quat="0.706604 0.707086 -0.0186056 -0.0198497" />
        <joint name="RL_hip_joint" type="hinge" axis="1 0 0" range="-0.75 0.75" armature="0.01" />
        <geom type="box" size="0.09 0.09 0.02" pos="0 0.12675 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.05 0.05 0.01" pos="0 0.00935 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip" quat="0 0 1 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="RL_thigh" pos="0 0.12675 0">
          <inertial pos="-0.000220117 -0.0301731 -0.0507383" mass="4.2" diaginertia="0.00814802 0.0459334 0.0487177" quat="0.57496 -0.44766 -0.466743 -0.50117" />
          <joint name="RL_thigh_joint" type="hinge" axis="0 1 0" range="-1 3.5" armature="0.01" />
          <geom type="box" size="0.175 0.025 0.04" pos="0 0 -0.175" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.05 0.05 0.01" pos="0 -0.0519 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="RL_calf" pos="0 0 -0.35">
            <inertial pos="0.0049483 0 -0.210919" mass="0.907" diaginertia="0.000406131 0.0160695 0.0162164" quat="0.496487 -0.49667 -0.503291 -0.503505" />
            <joint name="RL_calf_joint" type="hinge" axis="0 1 0" range="-2.6 -0.6" armature="0.01" />
            <geom type="box" size="0.175 0.02 0.025" pos="0 0 -0.175" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="RL_foot" type="sphere" size="0.04" pos="0 0 -0.35" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="FR_hip_joint" joint="FR_hip_joint" kp="229.364" kv="8.7941" forcerange="-91.0035 91.0035" ctrlrange="-0.75 0.75" />
    <position name="FR_thigh_joint" joint="FR_thigh_joint" kp="229.364" kv="8.7941" forcerange="-93.33 93.33" ctrlrange="-1 3.5" />
    <position name="FR_calf_joint" joint="FR_calf_joint" kp="229.364" kv="8.7941" forcerange="-140 140" ctrlrange="-2.6 -0.6" />
    <position name="FL_hip_joint" joint="FL_hip_joint" kp="229.364" kv="8.7941" forcerange="-91.0035 91.0035" ctrlrange="-0.75 0.75" />
    <position name="FL_thigh_joint" joint="FL_thigh_joint" kp="229.364" kv="8.7941" forcerange="-93.33 93.33" ctrlrange="-1 3.5" />
    <position name="FL_calf_joint" joint="FL_calf_joint" kp="229.364" kv="8.7941" forcerange="-140 140" ctrlrange="-2.6 -0.6" />
    <position name="RR_hip_joint" joint="RR_hip_joint" kp="229.364" kv="8.7941" forcerange="-91.0035 91.0035" ctrlrange="-0.75 0.75" />
    <position name="RR_thigh_joint" joint="RR_thigh_joint" kp="229.364" kv="8.7941" forcerange="-93.33 93.33" ctrlrange="-1 3.5" />
    <position name="RR_calf_joint" joint="RR_calf_joint" kp="229.364" kv="8.7941" forcerange="-140 140" ctrlrange="-2.6 -0.6" />
    <position name="RL_hip_joint" joint="RL_hip_joint" kp="229.364" kv="8.7941" forcerange="-91.0035 91.0035" ctrlrange="-0.75 0.75" />
    <position name="RL_thigh_joint" joint="RL_thigh_joint" kp="229.364" kv="8.7941" forcerange="-93.33 93.33" ctrlrange="-1 3.5" />
    <position name="RL_calf_joint" joint="RL_calf_joint" kp="229.364" kv="8.7941" forcerange="-140 140" ctrlrange="-2.6 -0.6" />
  </actuator>
</mujoco>
