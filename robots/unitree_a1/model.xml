<mujoco model="unitree_a1">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <asset>
    <mesh name="trunk" file="package://a1_description/meshes/trunk.dae" inertia="shell" />
    <mesh name="hip" file="package://a1_description/meshes/hip.dae" inertia="shell" />
    <mesh name="thigh_mirror" file="package://a1_description/meshes/thigh_mirror.dae" inertia="shell" />
    <mesh name="calf" file="package://a1_description/meshes/calf.dae" inertia="shell" />
    <mesh name="thigh" file="package://a1_description/meshes/thigh.dae" inertia="shell" />
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="trunk" pos="0 0 0.265713">
      <freejoint name="root" />
      <inertial pos="0 0.00409932 -0.000499917" mass="6.001" diaginertia="0.0159531 0.0378999 0.0457544" quat="0.999998 0.00174482 -0.00102444 0.000836908" />
      <geom type="box" size="0.1335 0.097 0.057" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.0005 0.0005 0.0005" contype="0" conaffinity="1" group="3" />
      <geom type="mesh" mesh="trunk" contype="0" conaffinity="0" group="2" mass="0" />
      <body name="FR_hip" pos="0.1805 -0.047 0">
        <inertial pos="-0.003311 -0.000635 3.1e-05" mass="0.696" diaginertia="0.000468983 0.00055293 0.000807752" quat="0.706424 0.707649 -0.0113281 -0.00832205" />
        <joint name="FR_hip_joint" type="hinge" axis="1 0 0" range="-0.802851 0.802851" armature="0.01" />
        <geom type="box" size="0.046 0.046 0.02" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.041 0.041 0.016" pos="0 -0.081 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip" quat="0 1 0 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="FR_thigh" pos="0 -0.0838 0">
          <inertial pos="-0.003237 0.022327 -0.027326" mass="1.013" diaginertia="0.00133944 0.00513936 0.00555739" quat="0.67753 -0.00751296 -0.735446 -0.0038869" />
          <joint name="FR_thigh_joint" type="hinge" axis="0 1 0" range="-1.0472 4.18879" armature="0.01" />
          <geom type="box" size="0.1 0.01225 0.017" pos="0 0 -0.1" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh_mirror" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="FR_calf" pos="0 0 -0.2">
            <inertial pos="0.00472659 0 -0.131975" mass="0.226" diaginertia="3.54834e-05 0.00339393 0.00340344" quat="0.512327 -0.512327 -0.487362 -0.487362" />
            <joint name="FR_calf_joint" type="hinge" axis="0 1 0" range="-2.69653 -0.916298" armature="0.01" />
            <geom type="box" size="0.1 0.008 0.008" pos="0 0 -0.1" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="FR_foot" type="sphere" size="0.02" pos="0 0 -0.2" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="FL_hip" pos="0.1805 0.047 0">
        <inertial pos="-0.003311 0.000635 3.1e-05" mass="0.696" diaginertia="0.000468983 0.00055293 0.000807752" quat="0.707649 0.706424 0.00832205 0.0113281" />
        <joint name="FL_hip_joint" type="hinge" axis="1 0 0" range="-0.802851 0.802851" armature="0.01" />
        <geom type="box" size="0.046 0.046 0.02" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.041 0.041 0.016" pos="0 0.081 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="FL_thigh" pos="0 0.0838 0">
          <inertial pos="-0.003237 -0.022327 -0.027326" mass="1.013" diaginertia="0.00133944 0.00513936 0.00555739" quat="0.67753 0.00751296 -0.735446 0.0038869" />
          <joint name="FL_thigh_joint" type="hinge" axis="0 1 0" range="-1.0472 4.18879" armature="0.01" />
          <geom type="box" size="0.1 0.01225 0.017" pos="0 0 -0.1" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="FL_calf" pos="0 0 -0.2">
            <inertial pos="0.00472659 0 -0.131975" mass="0.226" diaginertia="3.54834e-05 0.00339393 0.00340344" quat="0.512327 -0.512327 -0.487362 -0.487362" />
            <joint name="FL_calf_joint" type="hinge" axis="0 1 0" range="-2.69653 -0.916298" armature="0.01" />
            <geom type="box" size="0.1 0.008 0.008" pos="0 0 -0.1" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="FL_foot" type="sphere" size="0.02" pos="0 0 -0.2" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="RR_hip" pos="-0.1805 -0.047 0">
        <inertial pos="0.003311 -0.000635 3.1e-05" mass="0.696" diaginertia="0.000468983 0.00055293 0.000807752" quat="0.706424 0.707649 0.0113281 0.00832205" />
        <joint name="RR_hip_joint" type="hinge" axis="1 0 0" range="-0.802851 0.802851" armature="0.01" />
        <geom type="box" size="0.046 0.046 0.02" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.041 0.041 0.016" pos="0 -0.081 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip" quat="0 0 0 -1" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="RR_thigh" pos="0 -0.0838 0">
          <inertial pos="-0.003237 0.022327 -0.027326" mass="1.013" diaginertia="0.00133944 0.00513936 0.00555739" quat="0.67753 -0.00751296 -0.735446 -0.0038869" />
          <joint name="RR_thigh_joint" type="hinge" axis="0 1 0" range="-1.0472 4.18879" armature="0.01" />
          <geom type="box" size="0.1 0.01225 0.017" pos="0 0 -0.1" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh_mirror" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="RR_calf" pos="0 0 -0.2">
            <inertial pos="0.00472659 0 -0.131975" mass="0.226" diaginertia="3.54834e-05 0.00339393 0.00340344" quat="0.512327 -0.512327 -0.487362 -0.487362" />
            <joint name="RR_calf_joint" type="hinge" axis="0 1 0" range="-2.69653 -0.916298" armature="0.01" />
            <geom type="box" size="0.1 0.008 0.008" pos="0 0 -0.1" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="RR_foot" type="sphere" size="0.02" pos="0 0 -0.2" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="RL_hip" pos="-0.1805 0.047 0">
        <inertial pos="0.003311 0.000635 3.1e-05" mass="0.696" diaginertia="0.000468983 0.00055293 0.000807752" quat="0.707649 0.706424 -0.00832205 -0.0113281" />
        <joint name="RL_hip_joint" type="hinge" axis="1 0 0" range="-0.802851 0.802851" armature="0.01" />
        <geom type="box" size="0.046 0.046 0.02" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.041 0.041 0.016" pos="0 0.081 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip" quat="0 0 1 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="RL_thigh" pos="0 0.0838 0">
          <inertial pos="-0.003237 -0.022327 -0.027326" mass="1.013" diaginertia="0.00133944 0.00513936 0.00555739" quat="0.67753 0.00751296 -0.735446 0.0038869" />
          <joint name="RL_thigh_joint" type="hinge" axis="0 1 0" range="-1.0472 4.18879" armature="0.01" />
          <geom type="box" size="0.1 0.01225 0.017" pos="0 0 -0.1" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="RL_calf" pos="0 0 -0.2">
            <inertial pos="0.00472659 0 -0.131975" mass="0.226" diaginertia="3.54834e-05 0.00339393 0.00340344" quat="0.512327 -0.512327 -0.487362 -0.487362" />
            <joint name="RL_calf_joint" type="hinge" axis="0 1 0" range="-2.69653 -0.916298" armature="0.01" />
            <geom type="box" size="0.1 0.008 0.008" pos="0 0 -0.1" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom name="RL_foot" type="sphere" size="0.02" pos="0 0 -0.2" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="FR_hip_joint" joint="FR_hip_joint" kp="20" kv="0.5" forcerange="-33.5 33.5" ctrlrange="-0.802851 0.802851" />
    <position name="FR_thigh_joint" joint="FR_thigh_joint" kp="20" kv="0.5" forcerange="-33.5 33.5" ctrlrange="-1.0472 4.18879" />
    <position name="FR_calf_joint" joint="FR_calf_joint" kp="20" kv="0.5" forcerange="-33.5 33.5" ctrlrange="-2.69653 -0.916298" />
    <position name="FL_hip_joint" joint="FL_hip_joint" kp="20" kv="0.5" forcerange="-33.5 33.5" ctrlrange="-0.802851 0.802851" />
    <position name="FL_thigh_joint" joint="FL_thigh_joint" kp="20" kv="0.5" forcerange="-33.5 33.5" ctrlrange="-1.0472 4.18879" />
    <position name="FL_calf_joint" joint="FL_calf_joint" kp="20" kv="0.5" forcerange="-33.5 33.5" ctrlrange="-2.69653 -0.916298" />
    <position name="RR_hip_joint" joint="RR_hip_joint" kp="20" kv="0.5" forcerange="-33.5 33.5" ctrlrange="-0.802851 0.802851" />
    <position name="RR_thigh_joint" joint="RR_thigh_joint" kp="20" kv="0.5" forcerange="-33.5 33.5" ctrlrange="-1.0472 4.18879" />
    <position name="RR_calf_joint" joint="RR_calf_joint" kp="20" kv="0.5" forcerange="-33.5 33.5" ctrlrange="-2.69653 -0.916298" />
    <position name="RL_hip_joint" joint="RL_hip_joint" kp="20" kv="0.5" forcerange="-33.5 33.5" ctrlrange="-0.802851 0.802851" />
    <position name="RL_thigh_joint" joint="RL_thigh_joint" kp="20" kv="0.5" forcerange="-33.5 33.5" ctrlrange="-1.0472 4.18879" />
    <position name="RL_calf_joint" joint="RL_calf_joint" kp="20" kv="0.5" forcerange="-33.5 33.5" ctrlrange="-2.69653 -0.916298" />
  </actuator>
</mujoco>
