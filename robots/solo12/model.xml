<mujoco model="solo12">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <asset>
    <mesh name="solo_12_base" file="package://solo_description/meshes/stl/solo12/solo_12_base.stl" inertia="shell" />
    <mesh name="solo12_hip_fe_fl" file="package://solo_description/meshes/stl/solo12/solo12_hip_fe_fl.stl" inertia="shell" />
    <mesh name="solo_upper_leg_left_side" file="package://solo_description/meshes/stl/with_foot/solo_upper_leg_left_side.stl" inertia="shell" />
    <mesh name="solo_lower_leg_left_side" file="package://solo_description/meshes/stl/with_foot/solo_lower_leg_left_side.stl" inertia="shell" />
    <mesh name="solo_foot" file="package://solo_description/meshes/stl/with_foot/solo_foot.stl" inertia="shell" />
    <mesh name="solo12_hip_fe_fr" file="package://solo_description/meshes/stl/solo12/solo12_hip_fe_fr.stl" inertia="shell" />
    <mesh name="solo_upper_leg_right_side" file="package://solo_description/meshes/stl/with_foot/solo_upper_leg_right_side.stl" inertia="shell" />
    <mesh name="solo_lower_leg_right_side" file="package://solo_description/meshes/stl/with_foot/solo_lower_leg_right_side.stl" inertia="shell" />
    <mesh name="solo12_hip_fe_hl" file="package://solo_description/meshes/stl/solo12/solo12_hip_fe_hl.stl" inertia="shell" />
    <mesh name="solo12_hip_fe_hr" file="package://solo_description/meshes/stl/solo12/solo12_hip_fe_hr.stl" inertia="shell" />
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="base_link" pos="0 0 0.239228">
      <freejoint name="root" />
      <inertial pos="0 0 0" mass="1.16115" diaginertia="0.00578574 0.0193811 0.0247612" />
      <geom type="box" size="0.2241 0.109474 0.0265" pos="0 0 0.0015" contype="0" conaffinity="1" group="3" />
      <geom type="mesh" mesh="solo_12_base" contype="0" conaffinity="0" group="2" mass="0" />
      <body name="FL_SHOULDER" pos="0.1946 0.0875 0">
        <inertial pos="-0.078707 0.01 0" mass="0.148538" diaginertia="2.46069e-05 0.00041107 0.000417563" quat="0.705834 0.705834 -0.0424071 -0.0424071" />
        <joint name="FL_HAA" type="hinge" axis="1 0 0" range="-10 10" armature="0.01" />
        <geom type="box" size="0.080725 0.01955 0.0225" pos="-0.061225 -0.00555 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="solo12_hip_fe_fl" pos="0.0195 0 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="FL_UPPER_LEG" pos="0 0.014 0">
          <inertial pos="1.377e-05 0.0193585 -0.078707" mass="0.148538" diaginertia="2.46069e-05 0.00041107 0.000417563" quat="0.529086 -0.469114 -0.469114 -0.529086" />
          <joint name="FL_HFE" type="hinge" axis="0 1 0" range="-10 10" armature="0.01" />
          <geom type="box" size="0.0222 0.01945 0.09875" pos="0 0.018 -0.08325" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="solo_upper_leg_left_side" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="FL_LOWER_LEG" pos="0 0.03745 -0.16">
            <inertial pos="0 0.00789921 -0.102249" mass="0.0376361" diaginertia="2.62453e-06 0.000148819 0.000149205" quat="0.505259 -0.494685 -0.494685 -0.505259" />
            <joint name="FL_KFE" type="hinge" axis="0 1 0" range="-10 10" armature="0.01" />
            <geom type="box" size="0.013492 0.0135 0.0905" pos="-7.64197e-06 0.00795 -0.077" contype="0" conaffinity="1" group="3" />
            <geom name="FL_FOOT" type="sphere" size="0.00825" pos="-0.0101114 0.000573626 -0.170274" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="solo_lower_leg_left_side" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="solo_foot" pos="0 0.008 -0.16" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="FR_SHOULDER" pos="0.1946 -0.0875 0">
        <inertial pos="-0.078707 -0.01 0" mass="0.148538" diaginertia="2.46069e-05 0.00041107 0.000417563" quat="0.705834 0.705834 0.0424071 0.0424071" />
        <joint name="FR_HAA" type="hinge" axis="1 0 0" range="-10 10" armature="0.01" />
        <geom type="box" size="0.080725 0.01955 0.0225" pos="-0.061225 0.00555 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="solo12_hip_fe_fr" pos="0.0195 0 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="FR_UPPER_LEG" pos="0 -0.014 0">
          <inertial pos="-1.377e-05 -0.0193585 -0.078707" mass="0.148538" diaginertia="2.46069e-05 0.00041107 0.000417563" quat="0.469114 -0.529086 -0.529086 -0.469114" />
          <joint name="FR_HFE" type="hinge" axis="0 1 0" range="-10 10" armature="0.01" />
          <geom type="box" size="0.0222 0.01945 0.09875" pos="0 -0.018 -0.08325" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="solo_upper_leg_right_side" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="FR_LOWER_LEG" pos="0 -0.03745 -0.16">
            <inertial pos="0 -0.00789921 -0.102249" mass="0.0376361" diaginertia="2.62453e-06 0.000148819 0.000149205" quat="0.494685 -0.505259 -0.505259 -0.494685" />
            <joint name="FR_KFE" type="hinge" axis="0 1 0" range="-10 10" armature="0.01" />
            <geom type="box" size="0.013492 0.0135 0.0905" pos="7.64197e-06 -0.00795 -0.077" contype="0" conaffinity="1" group="3" />
            <geom name="FR_FOOT" type="sphere" size="0.00825" pos="-0.0101114 -0.000573626 -0.170274" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="solo_lower_leg_right_side" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="solo_foot" pos="0 -0.008 -0.16" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="HL_SHOULDER" pos="-0.1946 0.0875 0">
        <inertial pos="0.078707 0.01 0" mass="0.148538" diaginertia="2.46069e-05 0.00041107 0.000417563" quat="0.705834 0.705834 -0.0424071 -0.0424071" />
        <joint name="HL_HAA" type="hinge" axis="1 0 0" range="-10 10" armature="0.01" />
        <geom type="box" size="0.080725 0.01955 0.0225" pos="0.061225 -0.00555 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="solo12_hip_fe_hl" pos="-0.0195 0 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="HL_UPPER_LEG" pos="0 0.014 0">
          <inertial pos="1.377e-05 0.0193585 -0.078707" mass="0.148538" diaginertia="2.46069e-05 0.00041107 0.000417563" quat="0.529086 -0.469114 -0.469114 -0.529086" />
          <joint name="HL_HFE" type="hinge" axis="0 1 0" range="-10 10" armature="0.01" />
          <geom type="box" size="0.0222 0.01945 0.09875" pos="0 0.018 -0.08325" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="solo_upper_leg_left_side" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="HL_LOWER_LEG" pos="0 0.03745 -0.16">
            <inertial pos="0 0.00789921 -0.102249" mass="0.0376361" diaginertia="2.62453e-06 0.000148819 0.000149205" quat="0.505259 -0.494685 -0.494685 -0.505259" />
            <joint name="HL_KFE" type="hinge" axis="0 1 0" range="-10 10" armature="0.01" />
            <geom type="box" size="0.013492 0.0135 0.0905" pos="-7.64197e-06 0.00795 -0.077" contype="0" conaffinity="1" group="3" />
            <geom name="HL_FOOT" type="sphere" size="0.00825" pos="0.0101114 0.000573626 -0.170274" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="solo_lower_leg_left_side" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="solo_foot" pos="0 0.008 -0.16" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="HR_SHOULDER" pos="-0.1946 -0.0875 0">
        <inertial pos="0.078707 -0.01 0" mass="0.148538" diaginertia="2.46069e-05 0.00041107 0.000417563" quat="0.705834 0.705834 0.0424071 0.0424071" />
        <joint name="HR_HAA" type="hinge" axis="1 0 0" range="-10 10" armature="0.01" />
        <geom type="box" size="0.080725 0.01955 0.0225" pos="0.061225 0.00555 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="solo12_hip_fe_hr" pos="-0.0195 0 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="HR_UPPER_LEG" pos="0 -0.014 0">
          <inertial pos="-1.377e-05 -0.0193585 -0.078707" mass="0.148538" diaginertia="2.46069e-05 0.00041107 0.000417563" quat="0.469114 -0.529086 -0.529086 -0.469114" />
          <joint name="HR_HFE" type="hinge" axis="0 1 0" range="-10 10" armature="0.01" />
          <geom type="box" size="0.0222 0.01945 0.09875" pos="0 -0.018 -0.08325" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="solo_upper_leg_right_side" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="HR_LOWER_LEG" pos="0 -0.03745 -0.16">
            <inertial pos="0 -0.00789921 -0.102249" mass="0.0376361" diaginertia="2.62453e-06 0.000148819 0.000149205" quat="0.494685 -0.505259 -0.505259 -0.494685" />
            <joint name="HR_KFE" type="hinge" axis="0 1 0" range="-10 10" armature="0.01" />
            <geom type="box" size="0.013492 0.0135 0.0905" pos="7.64197e-06 -0.00795 -0.077" contype="0" conaffinity="1" group="3" />
            <geom name="HR_FOOT" type="sphere" size="0.00825" pos="0.0101114 -0.000573626 -0.170274" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="solo_lower_leg_right_side" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="solo_foot" pos="0 -0.008 -0.16" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="FL_HAA" joint="FL_HAA" kp="12.0299" kv="0.3007" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="FL_HFE" joint="FL_HFE" kp="12.0299" kv="0.3007" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="FL_KFE" joint="FL_KFE" kp="12.0299" kv="0.3007" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="FR_HAA" joint="FR_HAA" kp="12.0299" kv="0.3007" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="FR_HFE" joint="FR_HFE" kp="12.0299" kv="0.3007" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="FR_KFE" joint="FR_KFE" kp="12.0299" kv="0.3007" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="HL_HAA" joint="HL_HAA" kp="12.0299" kv="0.3007" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="HL_HFE" joint="HL_HFE" kp="12.0299" kv="0.3007" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="HL_KFE" joint="HL_KFE" kp="12.0299" kv="0.3007" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="HR_HAA" joint="HR_HAA" kp="12.0299" kv="0.3007" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="HR_HFE" joint="HR_HFE" kp="12.0299" kv="0.3007" forcerange="-1000 1000" ctrlrange="-10 10" />
    <position name="HR_KFE" joint="HR_KFE" kp="12.0299" kv="0.3007" forcerange="-1000 1000" ctrlrange="-10 10" />
  </actuator>
</mujoco>
