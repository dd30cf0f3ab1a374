<mujoco model="anymal_b">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <asset>
    <mesh name="anymal_base" file="package://anymal_b_simple_description/meshes/base/anymal_base.dae" inertia="shell" />
    <mesh name="anymal_hip_l" file="package://anymal_b_simple_description/meshes/hip/anymal_hip_l.dae" inertia="shell" />
    <mesh name="anymal_thigh" file="package://anymal_b_simple_description/meshes/thigh/anymal_thigh.dae" inertia="shell" />
    <mesh name="anymal_shank_l" file="package://anymal_b_simple_description/meshes/shank/anymal_shank_l.dae" inertia="shell" />
    <mesh name="anymal_foot" file="package://anymal_b_simple_description/meshes/foot/anymal_foot.dae" inertia="shell" />
    <mesh name="anymal_hip_r" file="package://anymal_b_simple_description/meshes/hip/anymal_hip_r.dae" inertia="shell" />
    <mesh name="anymal_shank_r" file="package://anymal_b_simple_description/meshes/shank/anymal_shank_r.dae" inertia="shell" />
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="base" pos="0 0 0.488097">
      <freejoint name="root" />
      <inertial pos="-0.00184194 -0.00122364 0.0506034" mass="16.8435" diaginertia="0.218479 0.624257 0.640634" quat="0.745089 0.666956 -0.00118416 0.0033919" />
      <geom type="box" size="0.2655 0.135 0.12" pos="0 0 0.08" contype="0" conaffinity="1" group="3" />
      <geom type="sphere" size="0.05" pos="0.227 0.116 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="sphere" size="0.05" pos="0.227 -0.116 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="sphere" size="0.05" pos="-0.227 0.116 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="sphere" size="0.05" pos="-0.227 -0.116 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.05 0.05 0.035" pos="0.2155 0 -0.09" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.05 0.05 0.035" pos="-0.2155 0 -0.09" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.2655 0.01 0.035" pos="0 0 -0.09" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.029 0.029 0.011" pos="0.038 0.06245 0.1727" quat="0 0 -1 0" contype="0" conaffinity="1" group="3" />
      <geom type="mesh" mesh="anymal_base" contype="0" conaffinity="0" group="2" mass="0" />
      <body name="LF_HIP" pos="0.277 0.116 0">
        <inertial pos="0.0645163 -0.0037871 -0.000152184" mass="1.42462" diaginertia="0.00197758 0.00230249 0.00243341" quat="0.722711 -0.0188603 -0.687071 -0.0725753" />
        <joint name="LF_HAA" type="hinge" axis="1 0 0" range="-9.42 9.42" armature="0.01" />
        <geom type="box" size="0.08 0.08 0.05" pos="0.0635 -0.009 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.045 0.045 0.015" pos="0.0635 -0.074 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="anymal_hip_l" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="LF_THIGH" pos="0.0635 0.041 0">
          <inertial pos="-0.00389797 0.0542266 -0.214583" mass="1.63498" diaginertia="0.00228302 0.0120427 0.0122697" quat="0.424897 -0.551699 -0.514476 -0.500405" />
          <joint name="LF_HFE" type="hinge" axis="0 1 0" range="-9.42 9.42" armature="0.01" />
          <geom type="box" size="0.04 0.02 0.125" pos="0 0.035 -0.125" quat="0.997373 0.0724365 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="sphere" size="0.06" pos="0 0.069 -0.25" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.066 0.066 0.06" pos="0 -0.005 0" quat="0.654029 0.75647 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="anymal_thigh" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="LF_SHANK" pos="0 0.109 -0.25">
            <inertial pos="0.0588517 -0.0108507 -0.0987049" mass="0.348375" diaginertia="0.000675026 0.00723783 0.00777339" quat="0.444273 -0.436162 -0.583027 -0.52198" />
            <joint name="LF_KFE" type="hinge" axis="0 1 0" range="-9.42 9.42" armature="0.01" />
            <geom type="box" size="0.04 0.035 0.065" pos="0.065 -0.015 0.01" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom type="capsule" size="0.015 0.145625" pos="0.1 -0.02 -0.160625" contype="0" conaffinity="1" group="3" />
            <geom name="LF_FOOT" type="sphere" size="0.031" pos="0.1 -0.02 -0.298" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="anymal_shank_l" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="anymal_foot" pos="0.1 -0.02 0.032" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="RF_HIP" pos="0.277 -0.116 0">
        <inertial pos="0.0645163 0.0037871 -0.000152184" mass="1.42462" diaginertia="0.00197758 0.00230249 0.00243341" quat="0.722711 0.0188603 -0.687071 0.0725753" />
        <joint name="RF_HAA" type="hinge" axis="1 0 0" range="-9.42 9.42" armature="0.01" />
        <geom type="box" size="0.08 0.08 0.05" pos="0.0635 0.009 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.045 0.045 0.015" pos="0.0635 0.074 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="anymal_hip_r" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="RF_THIGH" pos="0.0635 -0.041 0">
          <inertial pos="-0.00389797 -0.0542266 -0.214583" mass="1.63498" diaginertia="0.00228302 0.0120427 0.0122697" quat="0.551699 -0.424897 -0.500405 -0.514476" />
          <joint name="RF_HFE" type="hinge" axis="0 1 0" range="-9.42 9.42" armature="0.01" />
          <geom type="box" size="0.04 0.02 0.125" pos="0 -0.035 -0.125" quat="0.997373 -0.0724365 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="sphere" size="0.06" pos="0 -0.069 -0.25" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.066 0.066 0.06" pos="0 0.005 0" quat="0.654029 -0.75647 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="anymal_thigh" quat="1.34924e-11 -3.67321e-06 -3.67321e-06 -1" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="RF_SHANK" pos="0 -0.109 -0.25">
            <inertial pos="0.0588517 0.0108507 -0.0987049" mass="0.348375" diaginertia="0.000675026 0.00723783 0.00777339" quat="0.436162 -0.444273 -0.52198 -0.583027" />
            <joint name="RF_KFE" type="hinge" axis="0 1 0" range="-9.42 9.42" armature="0.01" />
            <geom type="box" size="0.04 0.035 0.065" pos="0.065 0.015 0.01" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom type="capsule" size="0.015 0.145625" pos="0.1 0.02 -0.160625" contype="0" conaffinity="1" group="3" />
            <geom name="RF_FOOT" type="sphere" size="0.031" pos="0.1 0.02 -0.298" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="anymal_shank_r" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="anymal_foot" pos="0.1 0.02 0.032" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="LH_HIP" pos="-0.277 0.116 0">
        <inertial pos="-0.0645163 -0.0037871 -0.000152184" mass="1.42462" diaginertia="0.00197758 0.00230249 0.00243341" quat="0.687071 0.0725753 -0.722711 0.0188603" />
        <joint name="LH_HAA" type="hinge" axis="1 0 0" range="-9.42 9.42" armature="0.01" />
        <geom type="box" size="0.08 0.08 0.05" pos="-0.0635 -0.009 0" quat="0.707107 -0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.045 0.045 0.015" pos="-0.0635 -0.074 0" quat="0.707107 -0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="anymal_hip_r" quat="0 0 0 1" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="LH_THIGH" pos="-0.0635 0.041 0">
          <inertial pos="0.00389797 0.0542266 -0.214583" mass="1.63498" diaginertia="0.00228302 0.0120427 0.0122697" quat="0.500405 -0.514476 -0.551699 -0.424897" />
          <joint name="LH_HFE" type="hinge" axis="0 1 0" range="-9.42 9.42" armature="0.01" />
          <geom type="box" size="0.04 0.02 0.125" pos="0 0.035 -0.125" quat="0.997373 0.0724365 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="sphere" size="0.06" pos="0 0.069 -0.25" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.066 0.066 0.06" pos="0 -0.005 0" quat="0.654029 0.75647 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="anymal_thigh" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="LH_SHANK" pos="0 0.109 -0.25">
            <inertial pos="-0.0588517 -0.0108507 -0.0987049" mass="0.348375" diaginertia="0.000675026 0.00723783 0.00777339" quat="0.52198 -0.583027 -0.436162 -0.444273" />
            <joint name="LH_KFE" type="hinge" axis="0 1 0" range="-9.42 9.42" armature="0.01" />
            <geom type="box" size="0.04 0.035 0.065" pos="-0.065 -0.015 0.01" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom type="capsule" size="0.015 0.145625" pos="-0.1 -0.02 -0.160625" contype="0" conaffinity="1" group="3" />
            <geom name="LH_FOOT" type="sphere" size="0.031" pos="-0.1 -0.02 -0.298" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="anymal_shank_r" quat="0 0 0 1" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="anymal_foot" pos="-0.1 -0.02 0.032" quat="0 0 0 1" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="RH_HIP" pos="-0.277 -0.116 0">
        <inertial pos="-0.0645163 0.0037871 -0.000152184" mass="1.42462" diaginertia="0.00197758 0.00230249 0.00243341" quat="0.687071 -0.0725753 -0.722711 -0.0188603" />
        <joint name="RH_HAA" type="hinge" axis="1 0 0" range="-9.42 9.42" armature="0.01" />
        <geom type="box" size="0.08 0.08 0.05" pos="-0.0635 0.009 0" quat="0.707107 -0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.045 0.045 0.015" pos="-0.0635 0.074 0" quat="0.707107 -0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="anymal_hip_l" quat="0 0 0 1" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="RH_THIGH" pos="-0.0635 -0.041 0">
          <inertial pos="0.00389797 -0.0542266 -0.214583" mass="1.63498" diaginertia="0.00228302 0.0120427 0.0122697" quat="0.514476 -0.500405 -0.424897 -0.551699" />
          <joint name="RH_HFE" type="hinge" axis="0 1 0" range="-9.42 9.42" armature="0.01" />
          <geom type="box" size="0.04 0.02 0.125" pos="0 -0.035 -0.125" quat="0.997373 -0.0724365 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="sphere" size="0.06" pos="0 -0.069 -0.25" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.066 0.066 0.06" pos="0 0.005 0" quat="0.654029 -0.75647 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="anymal_thigh" quat="0 0 0 1" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="RH_SHANK" pos="0 -0.109 -0.25">
            <inertial pos="-0.0588517 0.0108507 -0.0987049" mass="0.348375" diaginertia="0.000675026 0.00723783 0.00777339" quat="0.583027 -0.52198 -0.444273 -0.436162" />
            <joint name="RH_KFE" type="hinge" axis="0 1 0" range="-9.42 9.42" armature="0.01" />
            <geom type="box" size="0.04 0.035 0.065" pos="-0.065 0.015 0.01" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
            <geom type="capsule" size="0.015 0.145625" pos="-0.1 0.02 -0.160625" contype="0" conaffinity="1" group="3" />
            <geom name="RH_FOOT" type="sphere" size="0.031" pos="-0.1 0.02 -0.298" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="anymal_shank_l" quat="0 0 0 1" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="anymal_foot" pos="-0.1 0.02 0.032" quat="0 0 0 1" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="LF_HAA" joint="LF_HAA" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42 9.42" />
    <position name="LF_HFE" joint="LF_HFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42 9.42" />
    <position name="LF_KFE" joint="LF_KFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42 9.42" />
    <position name="RF_HAA" joint="RF_HAA" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42 9.42" />
    <position name="RF_HFE" joint="RF_HFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42 9.42" />
    <position name="RF_KFE" joint="RF_KFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42 9.42" />
    <position name="LH_HAA" joint="LH_HAA" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42 9.42" />
    <position name="LH_HFE" joint="LH_HFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42 9.42" />
    <position name="LH_KFE" joint="LH_KFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42 9.42" />
    <position name="RH_HAA" joint="RH_HAA" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42 9.42" />
    <position name="RH_HFE" joint="RH_HFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42 9.42" />
    <position name="RH_KFE" joint="RH_KFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42 9.42" />
  </actuator>
</mujoco>
