<mujoco model="unitree_go2">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <asset>
    <mesh name="base" file="package://go2_description/visuals/base.dae" inertia="shell" />
    <mesh name="hip" file="package://go2_description/visuals/hip.dae" inertia="shell" />
    <mesh name="thigh" file="package://go2_description/visuals/thigh.dae" inertia="shell" />
    <mesh name="calf" file="package://go2_description/visuals/calf.dae" inertia="shell" />
    <mesh name="foot" file="package://go2_description/visuals/foot.dae" inertia="shell" />
    <mesh name="thigh_mirror" file="package://go2_description/visuals/thigh_mirror.dae" inertia="shell" />
    <mesh name="calf_mirror" file="package://go2_description/visuals/calf_mirror.dae" inertia="shell" />
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="base" pos="0 0 0.342216">
      <freejoint name="root" />
      <inertial pos="0.0200792 0 -0.00510349" mass="7.277" diaginertia="0.0256883 0.102954 0.112672" quat="0.99996 0.00148842 0.00875677 -0.000803765" />
      <geom type="box" size="0.237137 0.0970034 0.0979786" pos="0.10914 -0.000222903 -0.0091574" contype="0" conaffinity="1" group="3" />
      <geom type="mesh" mesh="base" contype="0" conaffinity="0" group="2" mass="0" />
      <body name="FL_hip" pos="0.1934 0.0465 0">
        <inertial pos="-0.0047734 0.00169748 -9.28162e-05" mass="0.767" diaginertia="0.000539972 0.000658288 0.000998153" quat="0.708568 0.705625 0.0047953 -0.0015265" />
        <joint name="FL_hip_joint" type="hinge" axis="1 0 0" range="-1.0472 1.0472" armature="0.01" />
        <geom type="mesh" mesh="hip" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="FL_thigh" pos="0 0.0955 0">
          <inertial pos="-0.00347178 -0.0230207 -0.0303549" mass="1.241" diaginertia="0.00094178 0.00600351 0.00615153" quat="0.482755 -0.545474 -0.363821 -0.580551" />
          <joint name="FL_thigh_joint" type="hinge" axis="0 1 0" range="-1.5708 3.4907" armature="0.01" />
          <geom type="box" size="0.0484385 0.0366987 0.139005" pos="4.30476e-05 -0.0200891 -0.0883568" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="FL_calf" pos="0 0 -0.213">
            <inertial pos="0.0043501 -0.000773969 -0.135206" mass="0.194" diaginertia="4.33904e-05 0.00139457 0.00141561" quat="0.495947 -0.503968 -0.491827 -0.508094" />
            <joint name="FL_calf_joint" type="hinge" axis="0 1 0" range="-2.7227 -0.83776" armature="0.01" />
            <geom type="box" size="0.0162587 0.0191585 0.0861485" pos="0.0047952 0.000836933 -0.0554986" quat="0.564098 0.0652447 -0.0124249 -0.823032" contype="0" conaffinity="1" group="3" />
            <geom type="box" size="0.0186937 0.0222126 0.0395644" pos="0.0165833 0.000467964 -0.175491" quat="0.167915 0.674762 -0.702603 -0.151161" contype="0" conaffinity="1" group="3" />
            <geom name="FL_foot" type="sphere" size="0.0202287" pos="-0.00664379 3.58825e-05 -0.220055" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="foot" pos="0 0 -0.213" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="FR_hip" pos="0.1934 -0.0465 0">
        <inertial pos="-0.0047734 -0.00169748 -9.28162e-05" mass="0.767" diaginertia="0.000539972 0.000658288 0.000998153" quat="0.705625 0.708568 0.0015265 -0.0047953" />
        <joint name="FR_hip_joint" type="hinge" axis="1 0 0" range="-1.0472 1.0472" armature="0.01" />
        <geom type="mesh" mesh="hip" quat="4.63268e-05 1 0 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="FR_thigh" pos="0 -0.0955 0">
          <inertial pos="-0.00347178 0.0230207 -0.0303549" mass="1.241" diaginertia="0.00094178 0.00600351 0.00615153" quat="0.545474 -0.482755 -0.580551 -0.363821" />
          <joint name="FR_thigh_joint" type="hinge" axis="0 1 0" range="-1.5708 3.4907" armature="0.01" />
          <geom type="box" size="0.0484385 0.0366988 0.139005" pos="4.30513e-05 0.0200891 -0.0883568" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh_mirror" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="FR_calf" pos="0 0 -0.213">
            <inertial pos="0.0043501 0.000773969 -0.135206" mass="0.194" diaginertia="4.33904e-05 0.00139457 0.00141561" quat="0.503968 -0.495947 -0.508094 -0.491827" />
            <joint name="FR_calf_joint" type="hinge" axis="0 1 0" range="-2.7227 -0.83776" armature="0.01" />
            <geom type="box" size="0.0165698 0.0188204 0.0861361" pos="0.00489994 0.000829478 -0.0554612" quat="0.0152734 0.85754 0.51055 0.0610806" contype="0" conaffinity="1" group="3" />
            <geom type="box" size="0.0187319 0.0222126 0.0395644" pos="0.0165846 -0.000506038 -0.175492" quat="0.674762 0.167915 0.151161 0.702603" contype="0" conaffinity="1" group="3" />
            <geom name="FR_foot" type="sphere" size="0.0202287" pos="-0.00664379 3.58825e-05 -0.220055" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf_mirror" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="foot" pos="0 0 -0.213" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="RL_hip" pos="-0.1934 0.0465 0">
        <inertial pos="0.0047734 0.00169748 -9.28162e-05" mass="0.767" diaginertia="0.000539972 0.000658288 0.000998153" quat="0.708568 0.705625 -0.0047953 0.0015265" />
        <joint name="RL_hip_joint" type="hinge" axis="1 0 0" range="-1.0472 1.0472" armature="0.01" />
        <geom type="box" size="0.0590463 0.0377863 0.0492441" pos="0.0105732 -0.000269299 0.000145849" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip" quat="4.63268e-05 0 1 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="RL_thigh" pos="0 0.0955 0">
          <inertial pos="-0.00347178 -0.0230207 -0.0303549" mass="1.241" diaginertia="0.00094178 0.00600351 0.00615153" quat="0.482755 -0.545474 -0.363821 -0.580551" />
          <joint name="RL_thigh_joint" type="hinge" axis="0 1 0" range="-0.5236 4.5379" armature="0.01" />
          <geom type="box" size="0.0484385 0.0366987 0.139005" pos="4.30476e-05 -0.0200891 -0.0883568" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="RL_calf" pos="0 0 -0.213">
            <inertial pos="0.0043501 -0.000773969 -0.135206" mass="0.194" diaginertia="4.33904e-05 0.00139457 0.00141561" quat="0.495947 -0.503968 -0.491827 -0.508094" />
            <joint name="RL_calf_joint" type="hinge" axis="0 1 0" range="-2.7227 -0.83776" armature="0.01" />
            <geom type="box" size="0.0162587 0.0191585 0.0861485" pos="0.0047952 0.000836933 -0.0554986" quat="0.564098 0.0652447 -0.0124249 -0.823032" contype="0" conaffinity="1" group="3" />
            <geom type="box" size="0.0186937 0.0222126 0.0395644" pos="0.0165833 0.000467964 -0.175491" quat="0.167915 0.674762 -0.702603 -0.151161" contype="0" conaffinity="1" group="3" />
            <geom name="RL_foot" type="sphere" size="0.0202287" pos="-0.00664379 3.58825e-05 -0.220055" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="foot" pos="0 0 -0.213" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="RR_hip" pos="-0.1934 -0.0465 0">
        <inertial pos="0.0047734 -0.00169748 -9.28162e-05" mass="0.767" diaginertia="0.000539972 0.000658288 0.000998153" quat="0.705625 0.708568 -0.0015265 0.0047953" />
        <joint name="RR_hip_joint" type="hinge" axis="1 0 0" range="-1.0472 1.0472" armature="0.01" />
        <geom type="box" size="0.0590462 0.0377885 0.0492441" pos="0.0105732 0.000267131 -0.000147488" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip" quat="2.14617e-09 4.63268e-05 4.63268e-05 -1" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="RR_thigh" pos="0 -0.0955 0">
          <inertial pos="-0.00347178 0.0230207 -0.0303549" mass="1.241" diaginertia="0.00094178 0.00600351 0.00615153" quat="0.545474 -0.482755 -0.580551 -0.363821" />
          <joint name="RR_thigh_joint" type="hinge" axis="0 1 0" range="-0.5236 4.5379" armature="0.01" />
          <geom type="box" size="0.0484385 0.0366988 0.139005" pos="4.30513e-05 0.0200891 -0.0883568" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh_mirror" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="RR_calf" pos="0 0 -0.213">
            <inertial pos="0.0043501 0.000773969 -0.135206" mass="0.194" diaginertia="4.33904e-05 0.00139457 0.00141561" quat="0.503968 -0.495947 -0.508094 -0.491827" />
            <joint name="RR_calf_joint" type="hinge" axis="0 1 0" range="-2.7227 -0.83776" armature="0.01" />
            <geom type="box" size="0.0165698 0.0188204 0.0861361" pos="0.00489994 0.000829478 -0.0554612" quat="0.0152734 0.85754 0.51055 0.0610806" contype="0" conaffinity="1" group="3" />
            <geom type="box" size="0.0187319 0.0222126 0.0395644" pos="0.0165846 -0.000506038 -0.175492" quat="0.674762 0.167915 0.151161 0.702603" contype="0" conaffinity="1" group="3" />
            <geom name="RR_foot" type="sphere" size="0.0202287" pos="-0.00664379 3.58825e-05 -0.220055" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="calf_mirror" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="foot" pos="0 0 -0.213" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="FL_hip_joint" joint="FL_hip_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-1.0472 1.0472" />
    <position name="FL_thigh_joint" joint="FL_thigh_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-1.5708 3.4907" />
    <position name="FL_calf_joint" joint="FL_calf_joint" kp="20" kv="0.5" forcerange="-45.43 45.43" ctrlrange="-2.7227 -0.83776" />
    <position name="FR_hip_joint" joint="FR_hip_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-1.0472 1.0472" />
    <position name="FR_thigh_joint" joint="FR_thigh_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-1.5708 3.4907" />
    <position name="FR_calf_joint" joint="FR_calf_joint" kp="20" kv="0.5" forcerange="-45.43 45.43" ctrlrange="-2.7227 -0.83776" />
    <position name="RL_hip_joint" joint="RL_hip_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-1.0472 1.0472" />
    <position name="RL_thigh_joint" joint="RL_thigh_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-0.5236 4.5379" />
    <position name="RL_calf_joint" joint="RL_calf_joint" kp="20" kv="0.5" forcerange="-45.43 45.43" ctrlrange="-2.7227 -0.83776" />
    <position name="RR_hip_joint" joint="RR_hip_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-1.0472 1.0472" />
    <position name="RR_thigh_joint" joint="RR_thigh_joint" kp="20" kv="0.5" forcerange="-23.7 23.7" ctrlrange="-0.5236 4.5379" />
    <position name="RR_calf_joint" joint="RR_calf_joint" kp="20" kv="0.5" forcerange="-45.43 45.43" ctrlrange="-2.7227 -0.83776" />
  </actuator>
</mujoco>
