<mujoco model="bolt">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <asset>
    <mesh name="bolt_body" file="package://bolt_description/meshes/stl/bolt_body.stl" inertia="shell" />
    <mesh name="bolt_hip_fe_left_side" file="package://bolt_description/meshes/stl/bolt_hip_fe_left_side.stl" inertia="shell" />
    <mesh name="upper_leg_200mm_left_side" file="package://bolt_description/meshes/stl/upper_leg_200mm_left_side.stl" inertia="shell" />
    <mesh name="lower_leg_200mm_left_side" file="package://bolt_description/meshes/stl/lower_leg_200mm_left_side.stl" inertia="shell" />
    <mesh name="bolt_foot" file="package://bolt_description/meshes/stl/bolt_foot.stl" inertia="shell" />
    <mesh name="bolt_hip_fe_right_side" file="package://bolt_description/meshes/stl/bolt_hip_fe_right_side.stl" inertia="shell" />
    <mesh name="upper_leg_200mm_right_side" file="package://bolt_description/meshes/stl/upper_leg_200mm_right_side.stl" inertia="shell" />
    <mesh name="lower_leg_200mm_right_side" file="package://bolt_description/meshes/stl/lower_leg_200mm_right_side.stl" inertia="shell" />
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="base_link" pos="0 0 0.348098">
      <freejoint name="root" />
      <inertial pos="0 0 0" mass="0.614369" diaginertia="0.00578574 0.0193811 0.0247612" />
      <geom type="box" size="0.07725 0.0820744 0.0471294" pos="0.01325 0 0.0286294" contype="0" conaffinity="1" group="3" />
      <geom type="mesh" mesh="bolt_body" contype="0" conaffinity="0" group="2" mass="0" />
      <body name="FL_SHOULDER" pos="0 0.0636 0">
        <inertial pos="0.0170826 -0.00446892 -0.0109583" mass="0.140043" diaginertia="5.85997e-05 0.000103321 0.000140999" quat="0.750675 0.58233 0.212645 -0.228387" />
        <joint name="FL_HAA" type="hinge" axis="1 0 0" range="-10 10" armature="0.01" />
        <geom type="box" size="0.0521294 0.02025 0.0403156" pos="0.0286294 -0.00575 -0.0167774" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="bolt_hip_fe_left_side" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="FL_UPPER_LEG" pos="0 0.0145 -0.0386">
          <inertial pos="1.377e-05 0.0193585 -0.118707" mass="0.148538" diaginertia="2.46069e-05 0.00041107 0.000417563" quat="0.469498 -0.528636 -0.529537 -0.468729" />
          <joint name="FL_HFE" type="hinge" axis="0 1 0" range="-10 10" armature="0.01" />
          <geom type="box" size="0.0222 0.01945 0.11875" pos="0 0.018 -0.10325" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="upper_leg_200mm_left_side" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="FL_LOWER_LEG" pos="0 0.0374 -0.2">
            <inertial pos="0 0.00836718 -0.115919" mass="0.0311724" diaginertia="2.16816e-06 0.00011487 0.000115592" quat="0.495794 -0.504171 -0.504171 -0.495794" />
            <joint name="FL_KFE" type="hinge" axis="0 1 0" range="-10 10" armature="0.01" />
            <geom type="box" size="0.0135 0.007 0.113379" pos="0 0.007 -0.0998789" contype="0" conaffinity="1" group="3" />
            <geom name="FL_FOOT" type="sphere" size="0.00825" pos="-0.0108375 0.013812 -0.210038" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="lower_leg_200mm_left_side" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="bolt_foot" pos="0 0.008 -0.2" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="FR_SHOULDER" pos="0 -0.0636 0">
        <inertial pos="0.0170823 0.00447099 -0.0109585" mass="0.140044" diaginertia="5.8591e-05 0.000103316 0.000141003" quat="0.582458 0.750585 0.228373 -0.212628" />
        <joint name="FR_HAA" type="hinge" axis="1 0 0" range="-10 10" armature="0.01" />
        <geom type="box" size="0.0521294 0.0204325 0.0403035" pos="0.0286294 0.00562945 -0.0168377" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="bolt_hip_fe_right_side" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="FR_UPPER_LEG" pos="0 -0.0145 -0.0386">
          <inertial pos="-1.377e-05 -0.0193585 -0.118707" mass="0.148538" diaginertia="2.46069e-05 0.00041107 0.000417563" quat="0.529537 -0.468729 -0.469498 -0.528636" />
          <joint name="FR_HFE" type="hinge" axis="0 1 0" range="-10 10" armature="0.01" />
          <geom type="box" size="0.0222 0.01945 0.11875" pos="0 -0.018 -0.10325" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="upper_leg_200mm_right_side" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="FR_LOWER_LEG" pos="0 -0.0374 -0.2">
            <inertial pos="0 -0.00836718 -0.115919" mass="0.0311724" diaginertia="2.16816e-06 0.00011487 0.000115592" quat="0.504171 -0.495794 -0.495794 -0.504171" />
            <joint name="FR_KFE" type="hinge" axis="0 1 0" range="-10 10" armature="0.01" />
            <geom type="box" size="0.0135 0.007 0.113379" pos="0 -0.007 -0.0998789" contype="0" conaffinity="1" group="3" />
            <geom name="FR_FOOT" type="sphere" size="0.00825" pos="-0.0108375 -0.013812 -0.210038" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="lower_leg_200mm_right_side" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="bolt_foot" pos="0 -0.008 -0.2" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="FL_HAA" joint="FL_HAA" kp="35" kv="1" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="FL_HFE" joint="FL_HFE" kp="35" kv="1" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="FL_KFE" joint="FL_KFE" kp="35" kv="1" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="FR_HAA" joint="FR_HAA" kp="35" kv="1" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="FR_HFE" joint="FR_HFE" kp="35" kv="1" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="FR_KFE" joint="FR_KFE" kp="35" kv="1" forcerange="-1000 1000" ctrlrange="-10 10" />
  </actuator>
</mujoco>
