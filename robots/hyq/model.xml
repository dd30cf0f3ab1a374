<mujoco model="hyq">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <asset>
    <mesh name="trunk" file="package://hyq_description/meshes/trunk/trunk.dae" inertia="shell" />
    <mesh name="hipassembly" file="package://hyq_description/meshes/leg/hipassembly.dae" inertia="shell" />
    <mesh name="upperleg" file="package://hyq_description/meshes/leg/upperleg.dae" inertia="shell" />
    <mesh name="lowerleg" file="package://hyq_description/meshes/leg/lowerleg.dae" inertia="shell" />
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="base_link" pos="0 0 0.59926">
      <freejoint name="root" />
      <inertial pos="0.0560691 0.0214937 0.00360811" mass="60.978" diaginertia="1.56722 8.50282 9.20196" quat="0.999902 0.00373297 -0.0133421 -0.00199334" />
      <geom type="box" size="0.644898 0.297696 0.186857" pos="7.06785e-08 3.71733e-08 0.0831413" contype="0" conaffinity="1" group="3" />
      <geom type="mesh" mesh="trunk" contype="0" conaffinity="0" group="2" mass="0" />
      <body name="lf_hipassembly" pos="0.3735 0.207 0" quat="0 0.707107 0 -0.707107">
        <inertial pos="0.04263 0 0.16931" mass="2.93" diaginertia="0.00565384 0.0507658 0.0548604" quat="0.510854 -0.506619 -0.493654 -0.48854" />
        <joint name="lf_haa_joint" type="hinge" axis="0 0 1" range="-1.22173 0.436332" armature="0.01" damping="0.1" />
        <geom type="box" size="0.066 0.0355 0.186875" pos="0.0360148 8.56817e-08 0.163875" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hipassembly" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="lf_upperleg" pos="0.08 0 0" quat="0.707107 0.707107 0 0">
          <inertial pos="0.15074 -0.02625 0" mass="2.638" diaginertia="0.00329784 0.0275716 0.0281105" quat="0.997999 -0.00689089 0.00161998 0.0628398" />
          <joint name="lf_hfe_joint" type="hinge" axis="0 0 1" range="-0.872665 1.22173" armature="0.01" damping="0.1" />
          <geom type="box" size="0.197937 0.0393532 0.039" pos="0.175063 -0.014353 -2.98023e-08" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="upperleg" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="lf_lowerleg" pos="0.35 0 0">
            <inertial pos="0.1254 4e-05 -9.99999e-05" mass="0.881001" diaginertia="0.000470682 0.0123311 0.0125614" quat="0.708724 0.705481 -0.00210816 -0.00146084" />
            <joint name="lf_kfe_joint" type="hinge" axis="0 0 1" range="-2.44346 -0.349066" armature="0.01" damping="0.1" />
            <geom type="capsule" size="0.02 0.153" pos="0.173 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="lf_foot" type="sphere" size="0.02175" pos="0.346 0 0" quat="0.5 0.5 -0.5 -0.5" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="lowerleg" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="rf_hipassembly" pos="0.3735 -0.207 0" quat="0.707107 0 0.707107 0">
        <inertial pos="0.04263 0 -0.16931" mass="2.93" diaginertia="0.00565384 0.0507658 0.0548604" quat="0.48854 -0.493654 -0.506619 -0.510854" />
        <joint name="rf_haa_joint" type="hinge" axis="0 0 1" range="-1.22173 0.436332" armature="0.01" damping="0.1" />
        <geom type="box" size="0.066 0.0355 0.186875" pos="0.0360148 -8.56817e-08 -0.163875" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hipassembly" quat="0 -1 0 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="rf_upperleg" pos="0.08 0 0" quat="0.707107 -0.707107 0 0">
          <inertial pos="0.15074 -0.02625 0" mass="2.638" diaginertia="0.00329784 0.0275716 0.0281105" quat="0.997999 -0.00689089 0.00161998 0.0628398" />
          <joint name="rf_hfe_joint" type="hinge" axis="0 0 1" range="-0.872665 1.22173" armature="0.01" damping="0.1" />
          <geom type="box" size="0.197937 0.0393532 0.039" pos="0.175063 -0.014353 -2.98023e-08" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="upperleg" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="rf_lowerleg" pos="0.35 0 0">
            <inertial pos="0.1254 4e-05 -9.99999e-05" mass="0.881001" diaginertia="0.000470682 0.0123311 0.0125614" quat="0.708724 0.705481 -0.00210816 -0.00146084" />
            <joint name="rf_kfe_joint" type="hinge" axis="0 0 1" range="-2.44346 -0.349066" armature="0.01" damping="0.1" />
            <geom type="capsule" size="0.02 0.153" pos="0.173 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="rf_foot" type="sphere" size="0.02175" pos="0.346 0 0" quat="0.5 0.5 -0.5 -0.5" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="lowerleg" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="lh_hipassembly" pos="-0.3735 0.207 0" quat="0 0.707107 0 -0.707107">
        <inertial pos="0.04263 0 -0.16931" mass="2.93" diaginertia="0.00565384 0.0507658 0.0548604" quat="0.48854 -0.493654 -0.506619 -0.510854" />
        <joint name="lh_haa_joint" type="hinge" axis="0 0 1" range="-1.22173 0.436332" armature="0.01" damping="0.1" />
        <geom type="box" size="0.066 0.0355 0.186875" pos="0.0360148 -8.56817e-08 -0.163875" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hipassembly" quat="0 -1 0 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="lh_upperleg" pos="0.08 0 0" quat="0.707107 0.707107 0 0">
          <inertial pos="0.15074 0.02625 0" mass="2.638" diaginertia="0.00329784 0.0275716 0.0281105" quat="0.997999 -0.00689089 -0.00161998 -0.0628398" />
          <joint name="lh_hfe_joint" type="hinge" axis="0 0 1" range="-1.22173 0.872665" armature="0.01" damping="0.1" />
          <geom type="box" size="0.197937 0.0393532 0.039" pos="0.175063 0.014353 2.98023e-08" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="upperleg" quat="0 -1 0 0" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="lh_lowerleg" pos="0.35 0 0">
            <inertial pos="0.1254 -4e-05 9.99999e-05" mass="0.881001" diaginertia="0.000470705 0.0123311 0.0125613" quat="0.708706 0.705499 0.00199011 0.00146165" />
            <joint name="lh_kfe_joint" type="hinge" axis="0 0 1" range="0.349066 2.44346" armature="0.01" damping="0.1" />
            <geom type="capsule" size="0.02 0.153" pos="0.173 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="lh_foot" type="sphere" size="0.02175" pos="0.346 0 0" quat="0.5 0.5 -0.5 -0.5" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="lowerleg" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="rh_hipassembly" pos="-0.3735 -0.207 0" quat="0.707107 0 0.707107 0">
        <inertial pos="0.04263 0 0.16931" mass="2.93" diaginertia="0.00565384 0.0507658 0.0548604" quat="0.510854 -0.506619 -0.493654 -0.48854" />
        <joint name="rh_haa_joint" type="hinge" axis="0 0 1" range="-1.22173 0.436332" armature="0.01" damping="0.1" />
        <geom type="box" size="0.066 0.0355 0.186875" pos="0.0360148 8.56817e-08 0.163875" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hipassembly" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="rh_upperleg" pos="0.08 0 0" quat="0.707107 -0.707107 0 0">
          <inertial pos="0.15074 0.02625 0" mass="2.638" diaginertia="0.00329784 0.0275716 0.0281105" quat="0.997999 -0.00689089 -0.00161998 -0.0628398" />
          <joint name="rh_hfe_joint" type="hinge" axis="0 0 1" range="-1.22173 0.872665" armature="0.01" damping="0.1" />
          <geom type="box" size="0.197937 0.0393532 0.039" pos="0.175063 0.014353 2.98023e-08" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="upperleg" quat="0 -1 0 0" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="rh_lowerleg" pos="0.35 0 0">
            <inertial pos="0.1254 -4e-05 9.99999e-05" mass="0.881001" diaginertia="0.000470705 0.0123311 0.0125613" quat="0.708706 0.705499 0.00199011 0.00146165" />
            <joint name="rh_kfe_joint" type="hinge" axis="0 0 1" range="0.349066 2.44346" armature="0.01" damping="0.1" />
            <geom type="capsule" size="0.02 0.153" pos="0.173 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="rh_foot" type="sphere" size="0.02175" pos="0.346 0 0" quat="0.5 0.5 -0.5 -0.5" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="lowerleg" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="lf_haa_joint" joint="lf_haa_joint" kp="373.248" kv="9.3313" forcerange="-150 150" ctrlrange="-1.22173 0.436332" />
    <position name="lf_hfe_joint" joint="lf_hfe_joint" kp="373.248" kv="9.3313" forcerange="-150 150" ctrlrange="-0.872665 1.22173" />
    <position name="lf_kfe_joint" joint="lf_kfe_joint" kp="373.248" kv="9.3313" forcerange="-150 150" ctrlrange="-2.44346 -0.349066" />
    <position name="rf_haa_joint" joint="rf_haa_joint" kp="373.248" kv="9.3313" forcerange="-150 150" ctrlrange="-1.22173 0.436332" />
    <position name="rf_hfe_joint" joint="rf_hfe_joint" kp="373.248" kv="9.3313" forcerange="-150 150" ctrlrange="-0.872665 1.22173" />
    <position name="rf_kfe_joint" joint="rf_kfe_joint" kp="373.248" kv="9.3313" forcerange="-150 150" ctrlrange="-2.44346 -0.349066" />
    <position name="lh_haa_joint" joint="lh_haa_joint" kp="373.248" kv="9.3313" forcerange="-150 150" ctrlrange="-1.22173 0.436332" />
    <position name="lh_hfe_joint" joint="lh_hfe_joint" kp="373.248" kv="9.3313" forcerange="-150 150" ctrlrange="-1.22173 0.872665" />
    <position name="lh_kfe_joint" joint="lh_kfe_joint" kp="373.248" kv="9.3313" forcerange="-150 150" ctrlrange="0.349066 2.44346" />
    <position name="rh_haa_joint" joint="rh_haa_joint" kp="373.248" kv="9.3313" forcerange="-150 150" ctrlrange="-1.22173 0.436332" />
    <position name="rh_hfe_joint" joint="rh_hfe_joint" kp="373.248" kv="9.3313" forcerange="-150 150" ctrlrange="-1.22173 0.872665" />
    <position name="rh_kfe_joint" joint="rh_kfe_joint" kp="373.248" kv="9.3313" forcerange="-150 150" ctrlrange="0.349066 2.44346" />
  </actuator>
</mujoco>
