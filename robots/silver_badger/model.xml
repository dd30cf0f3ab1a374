<mujoco model="silver_badger">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="trunk" pos="0 0 0.448688">
      <freejoint name="root" />
      <inertial pos="-0.1975 0 0" mass="4" diaginertia="0.0200547 0.0561297 0.0627417" />
      <geom type="box" size="0.1925 0.1 0.071" pos="-0.1975 0 0" contype="0" conaffinity="1" group="3" />
      <body name="trunk_front">
        <inertial pos="0.1975 0 0" mass="4" diaginertia="0.0200547 0.0561297 0.0627417" />
        <joint name="spine_pitch" type="hinge" axis="0 1 0" range="-0.4 0.4" armature="0.015" damping="0.1" frictionloss="0.05" />
        <geom type="box" size="0.1925 0.1 0.071" pos="0.1975 0 0" contype="0" conaffinity="1" group="3" />
        <body name="FL_hip" pos="0.3 0.1 0">
          <inertial pos="0 0.04 0" mass="0.55" diaginertia="0.000556875 0.00160302 0.00160302" quat="0 0.707107 0.707107 0" />
          <joint name="FL_hip_abduction" type="hinge" axis="1 0 0" range="-0.6 0.6" armature="0.015" damping="0.1" frictionloss="0.05" />
          <geom type="capsule" size="0.045 0.024" pos="0 0.024 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
          <body name="FL_thigh" pos="0 0.08 0">
            <inertial pos="0 0 -0.115" mass="0.6" diaginertia="0.0001875 0.00401375 0.00401375" quat="0.707107 0 -0.707107 0" />
            <joint name="FL_hip_flexion" type="hinge" axis="0 1 0" range="-1.2 2.6" armature="0.015" damping="0.1" frictionloss="0.05" />
            <geom type="capsule" size="0.025 0.08" pos="0 0 -0.12" contype="0" conaffinity="1" group="3" />
            <body name="FL_shank" pos="0 0 -0.23">
              <inertial pos="0 0 -0.132692" mass="0.13" diaginertia="2.7e-05 0.000908058 0.000908058" quat="0.707107 0 -0.707107 0" />
              <joint name="FL_knee" type="hinge" axis="0 1 0" range="-2.7 -0.2" armature="0.015" damping="0.1" frictionloss="0.05" />
              <geom type="capsule" size="0.02 0.1025" pos="0 0 -0.1025" contype="0" conaffinity="1" group="3" />
              <geom name="FL_foot" type="sphere" size="0.025" pos="0 0 -0.23" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            </body>
          </body>
        </body>
        <body name="FR_hip" pos="0.3 -0.1 0">
          <inertial pos="0 -0.04 0" mass="0.55" diaginertia="0.000556875 0.00160302 0.00160302" quat="0 0.707107 0.707107 0" />
          <joint name="FR_hip_abduction" type="hinge" axis="1 0 0" range="-0.6 0.6" armature="0.015" damping="0.1" frictionloss="0.05" />
          <geom type="capsule" size="0.045 0.024" pos="0 -0.024 0" quat="0.707107 -0.707107 0 0" contype="0" conaffinity="1" group="3" />
          <body name="FR_thigh" pos="0 -0.08 0">
            <inertial pos="0 0 -0.115" mass="0.6" diaginertia="0.0001875 0.00401375 0.00401375" quat="0.707107 0 -0.707107 0" />
            <joint name="FR_hip_flexion" type="hinge" axis="0 1 0" range="-1.2 2.6" armature="0.015" damping="0.1" frictionloss="0.05" />
            <geom type="capsule" size="0.025 0.08" pos="0 0 -0.12" contype="0" conaffinity="1" group="3" />
            <body name="FR_shank" pos="0 0 -0.23">
              <inertial pos="0 0 -0.132692" mass="0.13" diaginertia="2.7e-05 0.000908058 0.000908058" quat="0.707107 0 -0.707107 0" />
              <joint name="FR_knee" type="hinge" axis="0 1 0" range="-2.7 -0.2" armature="0.015" damping="0.1" frictionloss="0.05" />
              <geom type="capsule" size="0.02 0.1025" pos="0 0 -0.1025" contype="0" conaffinity="1" group="3" />
              <geom name="FR_foot" type="sphere" size="0.025" pos="0 0 -0.23" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            </body>
          </body>
        </body>
      </body>
      <body name="RL_hip" pos="-0.3 0.1 0">
        <inertial pos="0 0.04 0" mass="0.55" diaginertia="0.000556875 0.00160302 0.00160302" quat="0 0.707107 0.707107 0" />
        <joint name="RL_hip_abduction" type="hinge" axis="1 0 0" range="-0.6 0.6" armature="0.015" damping="0.1" frictionloss="0.05" />
        <geom type="capsule" size="0.045 0.024" pos="0 0.024 0" quat="0.707107 0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <body name="RL_thigh" pos="0 0.08 0">
          <inertial pos="0 0 -0.115" mass="0.6" diaginertia="0.0001875 0.00401375 0.00401375" quat="0.707107 0 -0.707107 0" />
          <joint name="RL_hip_flexion" type="hinge" axis="0 1 0" range="-2.6 1.2" armature="0.015" damping="0.1" frictionloss="0.05" />
          <geom type="capsule" size="0.025 0.08" pos="0 0 -0.12" contype="0" conaffinity="1" group="3" />
          <body name="RL_shank" pos="0 0 -0.23">
            <inertial pos="0 0 -0.132692" mass="0.13" diaginertia="2.7e-05 0.000908058 0.000908058" quat="0.707107 0 -0.707107 0" />
            <joint name="RL_knee" type="hinge" axis="0 1 0" range="0.2 2.7" armature="0.015" damping="0.1" frictionloss="0.05" />
            <geom type="capsule" size="0.02 0.1025" pos="0 0 -0.1025" contype="0" conaffinity="1" group="3" />
            <geom name="RL_foot" type="sphere" size="0.025" pos="0 0 -0.23" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
          </body>
        </body>
      </body>
      <body name="RR_hip" pos="-0.3 -0.1 0">
        <inertial pos="0 -0.04 0" mass="0.55" diaginertia="0.000556875 0.00160302 0.00160302" quat="0 0.707107 0.707107 0" />
        <joint name="RR_hip_abduction" type="hinge" axis="1 0 0" range="-0.6 0.6" armature="0.015" damping="0.1" frictionloss="0.05" />
        <geom type="capsule" size="0.045 0.024" pos="0 -0.024 0" quat="0.707107 -0.707107 0 0" contype="0" conaffinity="1" group="3" />
        <body name="RR_thigh" pos="0 -0.08 0">
          <inertial pos="0 0 -0.115" mass="0.6" diaginertia="0.0001875 0.00401375 0.00401375" quat="0.707107 0 -0.707107 0" />
          <joint name="RR_hip_flexion" type="hinge" axis="0 1 0" range="-2.6 1.2" armature="0.015" damping="0.1" frictionloss="0.05" />
          <geom type="capsule" size="0.025 0.08" pos="0 0 -0.12" contype="0" conaffinity="1" group="3" />
          <body name="RR_shank" pos="0 0 -0.23">
            <inertial pos="0 0 -0.132692" mass="0.13" diaginertia="2.7e-05 0.000908058 0.000908058" quat="0.707107 0 -0.707107 0" />
            <joint name="RR_knee" type="hinge" axis="0 1 0" range="0.2 2.7" armature="0.015" damping="0.1" frictionloss="0.05" />
            <geom type="capsule" size="0.02 0.1025" pos="0 0 -0.1025" contype="0" conaffinity="1" group="3" />
            <geom name="RR_foot" type="sphere" size="0.025" pos="0 0 -0.23" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="spine_pitch" joint="spine_pitch" kp="20" kv="0.5" forcerange="-30 30" ctrlrange="-0.4 0.4" />
    <position name="FL_hip_abduction" joint="FL_hip_abduction" kp="20" kv="0.5" forcerange="-30 30" ctrlrange="-0.6 0.6" />
    <position name="FL_hip_flexion" joint="FL_hip_flexion" kp="20" kv="0.5" forcerange="-30 30" ctrlrange="-1.2 2.6" />
    <position name="FL_knee" joint="FL_knee" kp="20" kv="0.5" forcerange="-45 45" ctrlrange="-2.7 -0.2" />
    <position name="FR_hip_abduction" joint="FR_hip_abduction" kp="20" kv="0.5" forcerange="-30 30" ctrlrange="-0.6 0.6" />
    <position name="FR_hip_flexion" joint="FR_hip_flexion" kp="20" kv="0.5" forcerange="-30 30" ctrlrange="-1.2 2.6" />
    <position name="FR_knee" joint="FR_knee" kp="20" kv="0.5" forcerange="-45 45" ctrlrange="-2.7 -0.2" />
    <position name="RL_hip_abduction" joint="RL_hip_abduction" kp="20" kv="0.5" forcerange="-30 30" ctrlrange="-0.6 0.6" />
    <position name="RL_hip_flexion" joint="RL_hip_flexion" kp="20" kv="0.5" forcerange="-30 30" ctrlrange="-2.6 1.2" />
    <position name="RL_knee" joint="RL_knee" kp="20" kv="0.5" forcerange="-45 45" ctrlrange="0.2 2.7" />
    <position name="RR_hip_abduction" joint="RR_hip_abduction" kp="20" kv="0.5" forcerange="-30 30" ctrlrange="-0.6 0.6" />
    <position name="RR_hip_flexion" joint="RR_hip_flexion" kp="20" kv="0.5" forcerange="-30 30" ctrlrange="-2.6 1.2" />
    <position name="RR_knee" joint="RR_knee" kp="20" kv="0.5" forcerange="-45 45" ctrlrange="0.2 2.7" />
  </actuator>
</mujoco>
