<mujoco model="simple_humanoid">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="BODY" pos="0 0 0.678244">
      <freejoint name="root" />
      <inertial pos="0 0 0.0445" mass="33" diaginertia="2 2.00728 2.00728" quat="0.707107 0 -0.707107 0" />
      <geom type="capsule" size="0.0135 0.0315" pos="0 -0.045 0" quat="0.5 0.5 -0.5 0.5" contype="0" conaffinity="1" group="3" />
      <geom type="capsule" size="0.0135 0.0315" pos="0 0.045 0" quat="0.5 -0.5 0.5 0.5" contype="0" conaffinity="1" group="3" />
      <geom type="capsule" size="0.0264 0.0616" pos="0 0 0.088" quat="0.707107 0 0 0.707107" contype="0" conaffinity="1" group="3" />
      <body name="RLEG_LINK1" pos="0 -0.09 0">
        <inertial pos="0 -0.1 0" mass="2.5" diaginertia="1 1 1" />
        <joint name="RLEG_HIP_R" type="hinge" axis="1 0 0" range="-0.349066 1.5708" armature="0.01" />
        <body name="RLEG_LINK2">
          <inertial pos="0 0 -0.15" mass="2" diaginertia="1 1 1" />
          <joint name="RLEG_HIP_P" type="hinge" axis="0 1 0" range="-0.5236 0.5236" armature="0.01" />
          <geom type="capsule" size="0.05 0.12675" pos="0 0 -0.17675" quat="0 -0.707107 0.707107 0" contype="0" conaffinity="1" group="3" />
          <body name="RLEG_LINK3" pos="0 0 -0.3535">
            <inertial pos="0 -0.04 0" mass="5.1" diaginertia="1 1 1" />
            <joint name="RLEG_HIP_Y" type="hinge" axis="0 0 1" range="-2.095 0.7" armature="0.01" />
            <body name="RLEG_LINK4">
              <inertial pos="0 0 -0.3" mass="7" diaginertia="1 1 1" />
              <joint name="RLEG_KNEE" type="hinge" axis="0 1 0" range="0 2.618" armature="0.01" />
              <geom type="capsule" size="0.045 0.105" pos="0 0 -0.15" quat="0 -0.707107 0.707107 0" contype="0" conaffinity="1" group="3" />
              <body name="RLEG_LINK5" pos="0 0 -0.3">
                <inertial pos="-0.15 0 0" mass="2.5" diaginertia="1 1 1" />
                <joint name="RLEG_ANKLE_P" type="hinge" axis="0 1 0" range="0 2.618" armature="0.01" />
                <body name="r_ankle">
                  <inertial pos="0.28 0 -0.2" mass="1.9" diaginertia="1 1 1" />
                  <joint name="RLEG_ANKLE_R" type="hinge" axis="1 0 0" range="-1.27 0.68" armature="0.01" />
                  <geom name="r_ankle" type="sphere" size="0.0260863" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="LLEG_LINK1" pos="0 0.09 0">
        <inertial pos="0 0.1 0" mass="2.5" diaginertia="1 1 1" />
        <joint name="LLEG_HIP_R" type="hinge" axis="1 0 0" range="-0.349066 1.5708" armature="0.01" />
        <body name="LLEG_LINK2">
          <inertial pos="0 0 -0.15" mass="2" diaginertia="1 1 1" />
          <joint name="LLEG_HIP_P" type="hinge" axis="0 1 0" range="-0.349066 1.5708" armature="0.01" />
          <geom type="capsule" size="0.05 0.12675" pos="0 0 -0.17675" quat="0 -0.707107 0.707107 0" contype="0" conaffinity="1" group="3" />
          <body name="LLEG_LINK3" pos="0 0 -0.3535">
            <inertial pos="0 0.04 0" mass="5.1" diaginertia="1 1 1" />
            <joint name="LLEG_HIP_Y" type="hinge" axis="0 0 1" range="-0.5236 0.5236" armature="0.01" />
            <body name="LLEG_LINK4">
              <inertial pos="0 0 -0.3" mass="7" diaginertia="1 1 1" />
              <joint name="LLEG_KNEE" type="hinge" axis="0 1 0" range="-2.095 0.7" armature="0.01" />
              <geom type="capsule" size="0.045 0.105" pos="0 0 -0.15" quat="0 -0.707107 0.707107 0" contype="0" conaffinity="1" group="3" />
              <body name="LLEG_LINK5" pos="0 0 -0.3">
                <inertial pos="-0.15 0 0" mass="2.5" diaginertia="1 1 1" />
                <joint name="LLEG_ANKLE_P" type="hinge" axis="0 1 0" range="0 2.618" armature="0.01" />
                <body name="l_ankle">
                  <inertial pos="0.28 0 -0.2" mass="1.9" diaginertia="1 1 1" />
                  <joint name="LLEG_ANKLE_R" type="hinge" axis="1 0 0" range="-1.27 0.68" armature="0.01" />
                  <geom name="l_ankle" type="sphere" size="0.0260863" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="WAIST_LINK2" pos="0 0 0.176">
        <inertial pos="0.11 0 0.25" mass="30" diaginertia="1 1 1" />
        <joint name="WAIST_R" type="hinge" axis="1 0 0" range="-1.27 1.27" armature="0.01" />
        <geom type="capsule" size="0.05 0.125" pos="0 0 0.175" quat="0.707107 0 0 0.707107" contype="0" conaffinity="1" group="3" />
        <body name="torso" pos="0 0 0.35">
          <inertial pos="0 0 0" mass="13" diaginertia="1 1 1" />
          <joint name="CHEST" type="hinge" axis="0 0 1" range="-1.27 1.27" armature="0.01" />
          <geom type="capsule" size="0.0315 0.0735" pos="0 -0.105 0" quat="0.5 0.5 -0.5 0.5" contype="0" conaffinity="1" group="3" />
          <geom type="capsule" size="0.0315 0.0735" pos="0 0.105 0" quat="0.5 -0.5 0.5 0.5" contype="0" conaffinity="1" group="3" />
          <body name="RARM_LINK1" pos="0 -0.21 0">
            <inertial pos="0.1 0 0" mass="3" diaginertia="1 1 1" />
            <joint name="RARM_SHOULDER_P" type="hinge" axis="0 1 0" range="-1.5708 0.785398" armature="0.01" />
            <body name="RARM_LINK2">
              <inertial pos="0 0 -0.1" mass="0.6" diaginertia="1 1 1" />
              <joint name="RARM_SHOULDER_R" type="hinge" axis="1 0 0" range="0.00872665 2.87107" armature="0.01" />
              <geom type="capsule" size="0.03945 0.09205" pos="0 0 -0.1315" quat="0 -0.707107 0.707107 0" contype="0" conaffinity="1" group="3" />
              <body name="RARM_LINK3" pos="0 0 -0.263">
                <inertial pos="0 0 0" mass="1" diaginertia="1 1 1" />
                <joint name="RARM_SHOULDER_Y" type="hinge" axis="0 0 1" range="-2.42601 2.42601" armature="0.01" />
                <body name="RARM_LINK4">
                  <inertial pos="-0.0222222 0 -0.264667" mass="1.8" diaginertia="4.00303 4.00921 4.01223" quat="0.470324 -0.470324 -0.528011 -0.528011" />
                  <joint name="RARM_ELBOW" type="hinge" axis="0 1 0" range="-2.23402 0.00349066" armature="0.01" />
                  <geom type="capsule" size="0.03705 0.08645" pos="0 0 -0.1235" quat="0 -0.707107 0.707107 0" contype="0" conaffinity="1" group="3" />
                </body>
              </body>
            </body>
          </body>
          <body name="LARM_LINK1" pos="0 0.21 0">
            <inertial pos="0.1 0 0" mass="3" diaginertia="1 1 1" />
            <joint name="LARM_SHOULDER_P" type="hinge" axis="0 1 0" range="-1.5708 0.785398" armature="0.01" />
            <body name="LARM_LINK2">
              <inertial pos="0 0 -0.1" mass="0.6" diaginertia="1 1 1" />
              <joint name="LARM_SHOULDER_R" type="hinge" axis="1 0 0" range="0.00872665 2.87107" armature="0.01" />
              <geom type="capsule" size="0.03945 0.09205" pos="0 0 -0.1315" quat="0 -0.707107 0.707107 0" contype="0" conaffinity="1" group="3" />
              <body name="LARM_LINK3" pos="0 0 -0.263">
                <inertial pos="0 0 0" mass="1" diaginertia="1 1 1" />
                <joint name="LARM_SHOULDER_Y" type="hinge" axis="0 0 1" range="-1.5708 0.785398" armature="0.01" />
                <body name="LARM_LINK4">
                  <inertial pos="-0.0222222 0 -0.264667" mass="1.8" diaginertia="4.00303 4.00921 4.01223" quat="0.470324 -0.470324 -0.528011 -0.528011" />
                  <joint name="LARM_ELBOW" type="hinge" axis="0 1 0" range="-2.42601 2.42601" armature="0.01" />
                  <geom type="capsule" size="0.03705 0.08645" pos="0 0 -0.1235" quat="0 -0.707107 0.707107 0" contype="0" conaffinity="1" group="3" />
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="RLEG_HIP_R" joint="RLEG_HIP_R" kp="137.32" kv="3.0516" forcerange="-100 100" ctrlrange="-0.349066 1.5708" />
    <position name="RLEG_HIP_P" joint="RLEG_HIP_P" kp="137.32" kv="3.0516" forcerange="-160 160" ctrlrange="-0.5236 0.5236" />
    <position name="RLEG_HIP_Y" joint="RLEG_HIP_Y" kp="137.32" kv="3.0516" forcerange="-160 160" ctrlrange="-2.095 0.7" />
    <position name="RLEG_KNEE" joint="RLEG_KNEE" kp="137.32" kv="3.0516" forcerange="-300 300" ctrlrange="0 2.618" />
    <position name="RLEG_ANKLE_P" joint="RLEG_ANKLE_P" kp="137.32" kv="3.0516" forcerange="-30 30" ctrlrange="0 2.618" />
    <position name="RLEG_ANKLE_R" joint="RLEG_ANKLE_R" kp="137.32" kv="3.0516" forcerange="-160 160" ctrlrange="-1.27 0.68" />
    <position name="LLEG_HIP_R" joint="LLEG_HIP_R" kp="137.32" kv="3.0516" forcerange="-100 100" ctrlrange="-0.349066 1.5708" />
    <position name="LLEG_HIP_P" joint="LLEG_HIP_P" kp="137.32" kv="3.0516" forcerange="-100 100" ctrlrange="-0.349066 1.5708" />
    <position name="LLEG_HIP_Y" joint="LLEG_HIP_Y" kp="137.32" kv="3.0516" forcerange="-160 160" ctrlrange="-0.5236 0.5236" />
    <position name="LLEG_KNEE" joint="LLEG_KNEE" kp="137.32" kv="3.0516" forcerange="-160 160" ctrlrange="-2.095 0.7" />
    <position name="LLEG_ANKLE_P" joint="LLEG_ANKLE_P" kp="137.32" kv="3.0516" forcerange="-300 300" ctrlrange="0 2.618" />
    <position name="LLEG_ANKLE_R" joint="LLEG_ANKLE_R" kp="137.32" kv="3.0516" forcerange="-160 160" ctrlrange="-1.27 0.68" />
    <position name="WAIST_R" joint="WAIST_R" kp="137.32" kv="3.0516" forcerange="-30 30" ctrlrange="-1.27 1.27" />
    <position name="CHEST" joint="CHEST" kp="137.32" kv="3.0516" forcerange="-30 30" ctrlrange="-1.27 1.27" />
    <position name="RARM_SHOULDER_P" joint="RARM_SHOULDER_P" kp="137.32" kv="3.0516" forcerange="-100 100" ctrlrange="-1.5708 0.785398" />
    <position name="RARM_SHOULDER_R" joint="RARM_SHOULDER_R" kp="137.32" kv="3.0516" forcerange="-100 100" ctrlrange="0.00872665 2.87107" />
    <position name="RARM_SHOULDER_Y" joint="RARM_SHOULDER_Y" kp="137.32" kv="3.0516" forcerange="-70 70" ctrlrange="-2.42601 2.42601" />
    <position name="RARM_ELBOW" joint="RARM_ELBOW" kp="137.32" kv="3.0516" forcerange="-70 70" ctrlrange="-2.23402 0.00349066" />
    <position name="LARM_SHOULDER_P" joint="LARM_SHOULDER_P" kp="137.32" kv="3.0516" forcerange="-100 100" ctrlrange="-1.5708 0.785398" />
    <position name="LARM_SHOULDER_R" joint="LARM_SHOULDER_R" kp="137.32" kv="3.0516" forcerange="-100 100" ctrlrange="0.00872665 2.87107" />
    <position name="LARM_SHOULDER_Y" joint="LARM_SHOULDER_Y" kp="137.32" kv="3.0516" forcerange="-100 100" ctrlrange="-1.5708 0.785398" />
    <position name="LARM_ELBOW" joint="LARM_ELBOW" kp="137.32" kv="3.0516" forcerange="-70 70" ctrlrange="-2.42601 2.42601" />
  </actuator>
</mujoco>
