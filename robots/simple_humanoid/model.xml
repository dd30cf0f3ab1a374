<mujoco model="simple_humanoid">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="BODY" pos="0 0 0.638453">
      <freejoint name="root" />
      <inertial pos="0 0 0.0375" mass="27" diaginertia="1 1 1" />
      <geom type="box" size="1 1 0.5" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.5 0.5 0.5" contype="0" conaffinity="1" group="3" />
      <body name="RLEG_LINK1" pos="0 -0.09 0">
        <inertial pos="0 -0.1 0" mass="2.5" diaginertia="1 1 1" />
        <joint name="RLEG_HIP_R" type="hinge" axis="1 0 0" range="-0.349066 1.5708" armature="0.01" />
        <body name="RLEG_LINK2">
          <inertial pos="0 0 -0.15" mass="2" diaginertia="1 1 1" />
          <joint name="RLEG_HIP_P" type="hinge" axis="0 1 0" range="-0.5236 0.5236" armature="0.01" />
          <body name="RLEG_LINK3" pos="0 0 -0.3535">
            <inertial pos="0 -0.04 0" mass="5.1" diaginertia="1 1 1" />
            <joint name="RLEG_HIP_Y" type="hinge" axis="0 0 1" range="-2.095 0.7" armature="0.01" />
            <body name="RLEG_LINK4">
              <inertial pos="0 0 -0.3" mass="7" diaginertia="1 1 1" />
              <joint name="RLEG_KNEE" type="hinge" axis="0 1 0" range="0 2.618" armature="0.01" />
              <body name="RLEG_LINK5" pos="0 0 -0.3">
                <inertial pos="-0.15 0 0" mass="2.5" diaginertia="1 1 1" />
                <joint name="RLEG_ANKLE_P" type="hinge" axis="0 1 0" range="0 2.618" armature="0.01" />
                <body name="r_ankle">
                  <inertial pos="0.28 0 -0.2" mass="1.9" diaginertia="1 1 1" />
                  <joint name="RLEG_ANKLE_R" type="hinge" axis="1 0 0" range="-1.27 0.68" armature="0.01" />
                  <geom name="r_ankle" type="sphere" size="0.0245559" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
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
          <body name="LLEG_LINK3" pos="0 0 -0.3535">
            <inertial pos="0 0.04 0" mass="5.1" diaginertia="1 1 1" />
            <joint name="LLEG_HIP_Y" type="hinge" axis="0 0 1" range="-0.5236 0.5236" armature="0.01" />
            <body name="LLEG_LINK4">
              <inertial pos="0 0 -0.3" mass="7" diaginertia="1 1 1" />
              <joint name="LLEG_KNEE" type="hinge" axis="0 1 0" range="-2.095 0.7" armature="0.01" />
              <body name="LLEG_LINK5" pos="0 0 -0.3">
                <inertial pos="-0.15 0 0" mass="2.5" diaginertia="1 1 1" />
                <joint name="LLEG_ANKLE_P" type="hinge" axis="0 1 0" range="0 2.618" armature="0.01" />
                <body name="l_ankle">
                  <inertial pos="0.28 0 -0.2" mass="1.9" diaginertia="1 1 1" />
                  <joint name="LLEG_ANKLE_R" type="hinge" axis="1 0 0" range="-1.27 0.68" armature="0.01" />
                  <geom name="l_ankle" type="sphere" size="0.0245559" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="WAIST_LINK1" pos="0 0 0.176">
        <inertial pos="0 0 -0.1" mass="6" diaginertia="1 1 1" />
        <joint name="WAIST_P" type="hinge" axis="0 1 0" range="-1.27 1.27" armature="0.01" />
        <body name="WAIST_LINK2">
          <inertial pos="0.11 0 0.25" mass="30" diaginertia="1 1 1" />
          <joint name="WAIST_R" type="hinge" axis="1 0 0" range="-1.27 1.27" armature="0.01" />
          <body name="torso" pos="0 0 0.35">
            <inertial pos="0 0 0" mass="13" diaginertia="1 1 1" />
            <joint name="CHEST" type="hinge" axis="0 0 1" range="-1.27 1.27" armature="0.01" />
            <body name="RARM_LINK1" pos="0 -0.21 0">
              <inertial pos="0.1 0 0" mass="3" diaginertia="1 1 1" />
              <joint name="RARM_SHOULDER_P" type="hinge" axis="0 1 0" range="-1.5708 0.785398" armature="0.01" />
              <body name="RARM_LINK2">
                <inertial pos="0 0 -0.1" mass="0.6" diaginertia="1 1 1" />
                <joint name="RARM_SHOULDER_R" type="hinge" axis="1 0 0" range="0.00872665 2.87107" armature="0.01" />
                <body name="RARM_LINK3" pos="0 0 -0.263">
                  <inertial pos="0 0 0" mass="1" diaginertia="1 1 1" />
                  <joint name="RARM_SHOULDER_Y" type="hinge" axis="0 0 1" range="-2.42601 2.42601" armature="0.01" />
                  <body name="RARM_LINK4">
                    <inertial pos="0 0 -0.3" mass="0.6" diaginertia="1 1 1" />
                    <joint name="RARM_ELBOW" type="hinge" axis="0 1 0" range="-2.23402 0.00349066" armature="0.01" />
                    <body name="RARM_LINK5" pos="0 0 -0.247">
                      <inertial pos="0 0 0.1" mass="0.4" diaginertia="1 1 1" />
                      <joint name="RARM_WRIST_Y" type="hinge" axis="0 0 1" range="-2.51327 2.51327" armature="0.01" />
                      <body name="RARM_LINK6">
                        <inertial pos="-0.1 0 0" mass="0.4" diaginertia="1 1 1" />
                        <joint name="RARM_WRIST_P" type="hinge" axis="0 1 0" range="-1.37008 1.37008" armature="0.01" />
                        <body name="r_wrist">
                          <inertial pos="0 0 -0.1" mass="0.4" diaginertia="1 1 1" />
                          <joint name="RARM_WRIST_R" type="hinge" axis="1 0 0" range="-0.680678 0.680678" armature="0.01" />
                        </body>
                      </body>
                    </body>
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
                <body name="LARM_LINK3" pos="0 0 -0.263">
                  <inertial pos="0 0 0" mass="1" diaginertia="1 1 1" />
                  <joint name="LARM_SHOULDER_Y" type="hinge" axis="0 0 1" range="-1.5708 0.785398" armature="0.01" />
                  <body name="LARM_LINK4">
                    <inertial pos="0 0 -0.3" mass="0.6" diaginertia="1 1 1" />
                    <joint name="LARM_ELBOW" type="hinge" axis="0 1 0" range="-2.42601 2.42601" armature="0.01" />
                    <body name="LARM_LINK5" pos="0 0 -0.247">
                      <inertial pos="0 0 0.1" mass="0.4" diaginertia="1 1 1" />
                      <joint name="LARM_WRIST_Y" type="hinge" axis="0 0 1" range="-2.23402 0.00349066" armature="0.01" />
                      <body name="LARM_LINK6">
                        <inertial pos="-0.1 0 0" mass="0.4" diaginertia="1 1 1" />
                        <joint name="LARM_WRIST_P" type="hinge" axis="0 1 0" range="-2.51327 2.51327" armature="0.01" />
                        <body name="l_wrist">
                          <inertial pos="0 0 -0.1" mass="0.4" diaginertia="1 1 1" />
                          <joint name="LARM_WRIST_R" type="hinge" axis="1 0 0" range="-1.37008 1.37008" armature="0.01" />
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="RLEG_HIP_R" joint="RLEG_HIP_R" kp="375.13" kv="9.3783" forcerange="-100 100" ctrlrange="-0.349066 1.5708" />
    <position name="RLEG_HIP_P" joint="RLEG_HIP_P" kp="375.13" kv="9.3783" forcerange="-160 160" ctrlrange="-0.5236 0.5236" />
    <position name="RLEG_HIP_Y" joint="RLEG_HIP_Y" kp="375.13" kv="9.3783" forcerange="-160 160" ctrlrange="-2.095 0.7" />
    <position name="RLEG_KNEE" joint="RLEG_KNEE" kp="375.13" kv="9.3783" forcerange="-300 300" ctrlrange="0 2.618" />
    <position name="RLEG_ANKLE_P" joint="RLEG_ANKLE_P" kp="375.13" kv="9.3783" forcerange="-30 30" ctrlrange="0 2.618" />
    <position name="RLEG_ANKLE_R" joint="RLEG_ANKLE_R" kp="375.13" kv="9.3783" forcerange="-160 160" ctrlrange="-1.27 0.68" />
    <position name="LLEG_HIP_R" joint="LLEG_HIP_R" kp="375.13" kv="9.3783" forcerange="-100 100" ctrlrange="-0.349066 1.5708" />
    <position name="LLEG_HIP_P" joint="LLEG_HIP_P" kp="375.13" kv="9.3783" forcerange="-100 100" ctrlrange="-0.349066 1.5708" />
    <position name="LLEG_HIP_Y" joint="LLEG_HIP_Y" kp="375.13" kv="9.3783" forcerange="-160 160" ctrlrange="-0.5236 0.5236" />
    <position name="LLEG_KNEE" joint="LLEG_KNEE" kp="375.13" kv="9.3783" forcerange="-160 160" ctrlrange="-2.095 0.7" />
    <position name="LLEG_ANKLE_P" joint="LLEG_ANKLE_P" kp="375.13" kv="9.3783" forcerange="-300 300" ctrlrange="0 2.618" />
    <position name="LLEG_ANKLE_R" joint="LLEG_ANKLE_R" kp="375.13" kv="9.3783" forcerange="-160 160" ctrlrange="-1.27 0.68" />
    <position name="WAIST_P" joint="WAIST_P" kp="375.13" kv="9.3783" forcerange="-30 30" ctrlrange="-1.27 1.27" />
    <position name="WAIST_R" joint="WAIST_R" kp="375.13" kv="9.3783" forcerange="-30 30" ctrlrange="-1.27 1.27" />
    <position name="CHEST" joint="CHEST" kp="375.13" kv="9.3783" forcerange="-30 30" ctrlrange="-1.27 1.27" />
    <position name="RARM_SHOULDER_P" joint="RARM_SHOULDER_P" kp="375.13" kv="9.3783" forcerange="-100 100" ctrlrange="-1.5708 0.785398" />
    <position name="RARM_SHOULDER_R" joint="RARM_SHOULDER_R" kp="375.13" kv="9.3783" forcerange="-100 100" ctrlrange="0.00872665 2.87107" />
    <position name="RARM_SHOULDER_Y" joint="RARM_SHOULDER_Y" kp="375.13" kv="9.3783" forcerange="-70 70" ctrlrange="-2.42601 2.42601" />
    <position name="RARM_ELBOW" joint="RARM_ELBOW" kp="375.13" kv="9.3783" forcerange="-70 70" ctrlrange="-2.23402 0.00349066" />
    <position name="RARM_WRIST_Y" joint="RARM_WRIST_Y" kp="375.13" kv="9.3783" forcerange="-20 20" ctrlrange="-2.51327 2.51327" />
    <position name="RARM_WRIST_P" joint="RARM_WRIST_P" kp="375.13" kv="9.3783" forcerange="-8 8" ctrlrange="-1.37008 1.37008" />
    <position name="RARM_WRIST_R" joint="RARM_WRIST_R" kp="375.13" kv="9.3783" forcerange="-8 8" ctrlrange="-0.680678 0.680678" />
    <position name="LARM_SHOULDER_P" joint="LARM_SHOULDER_P" kp="375.13" kv="9.3783" forcerange="-100 100" ctrlrange="-1.5708 0.785398" />
    <position name="LARM_SHOULDER_R" joint="LARM_SHOULDER_R" kp="375.13" kv="9.3783" forcerange="-100 100" ctrlrange="0.00872665 2.87107" />
    <position name="LARM_SHOULDER_Y" joint="LARM_SHOULDER_Y" kp="375.13" kv="9.3783" forcerange="-100 100" ctrlrange="-1.5708 0.785398" />
    <position name="LARM_ELBOW" joint="LARM_ELBOW" kp="375.13" kv="9.3783" forcerange="-70 70" ctrlrange="-2.42601 2.42601" />
    <position name="LARM_WRIST_Y" joint="LARM_WRIST_Y" kp="375.13" kv="9.3783" forcerange="-70 70" ctrlrange="-2.23402 0.00349066" />
    <position name="LARM_WRIST_P" joint="LARM_WRIST_P" kp="375.13" kv="9.3783" forcerange="-20 20" ctrlrange="-2.51327 2.51327" />
    <position name="LARM_WRIST_R" joint="LARM_WRIST_R" kp="375.13" kv="9.3783" forcerange="-8 8" ctrlrange="-1.37008 1.37008" />
  </actuator>
</mujoco>
