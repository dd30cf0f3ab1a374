<mujoco model="hexapod">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="trunk" pos="0 0 0.165186">
      <freejoint name="root" />
      <inertial pos="0 0 0.0165" mass="1" diaginertia="0.00235442 0.00496108 0.00539333" />
      <geom type="box" size="0.12 0.07 0.035" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.08 0.05 0.02" pos="0 0 0.055" contype="0" conaffinity="1" group="3" />
      <body name="LF_coxa" pos="0.1035 0.07 0" quat="0.866025 0 0 0.5">
        <inertial pos="0.03 0 0" mass="0.03" diaginertia="2.16e-06 1.872e-05 1.872e-05" />
        <joint name="LF_coxa_yaw" type="hinge" axis="0 0 1" range="-0.8 0.8" armature="0.01" damping="0.05" frictionloss="0.02" />
        <geom type="capsule" size="0.012 0.03" pos="0.03 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
        <body name="LF_femur" pos="0.06 0 0">
          <inertial pos="0.07 0 0" mass="0.05" diaginertia="3.6e-06 0.000113867 0.000113867" />
          <joint name="LF_femur_pitch" type="hinge" axis="0 -1 0" range="-1.2 1.5" armature="0.01" damping="0.05" frictionloss="0.02" />
          <geom type="capsule" size="0.012 0.06" pos="0.07 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
          <body name="LF_tibia" pos="0.14 0 0">
            <inertial pos="0 0 -0.115714" mass="0.07" diaginertia="3.656e-06 0.000283554 0.000283554" quat="0.707107 0 -0.707107 0" />
            <joint name="LF_tibia_pitch" type="hinge" axis="0 -1 0" range="-1.6 1.2" armature="0.01" damping="0.05" frictionloss="0.02" />
            <geom type="capsule" size="0.0096 0.0785" pos="0 0 -0.0885" contype="0" conaffinity="1" group="3" />
            <geom name="LF_foot" type="sphere" size="0.013" pos="0 0 -0.18" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
          </body>
        </body>
      </body>
      <body name="LM_coxa" pos="0 0.07 0" quat="0.707107 0 0 0.707107">
        <inertial pos="0.03 0 0" mass="0.03" diaginertia="2.16e-06 1.872e-05 1.872e-05" />
        <joint name="LM_coxa_yaw" type="hinge" axis="0 0 1" range="-0.8 0.8" armature="0.01" damping="0.05" frictionloss="0.02" />
        <geom type="capsule" size="0.012 0.03" pos="0.03 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
        <body name="LM_femur" pos="0.06 0 0">
          <inertial pos="0.07 0 0" mass="0.05" diaginertia="3.6e-06 0.000113867 0.000113867" />
          <joint name="LM_femur_pitch" type="hinge" axis="0 -1 0" range="-1.2 1.5" armature="0.01" damping="0.05" frictionloss="0.02" />
          <geom type="capsule" size="0.012 0.06" pos="0.07 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
          <body name="LM_tibia" pos="0.14 0 0">
            <inertial pos="0 0 -0.115714" mass="0.07" diaginertia="3.656e-06 0.000283554 0.000283554" quat="0.707107 0 -0.707107 0" />
            <joint name="LM_tibia_pitch" type="hinge" axis="0 -1 0" range="-1.6 1.2" armature="0.01" damping="0.05" frictionloss="0.02" />
            <geom type="capsule" size="0.0096 0.0785" pos="0 0 -0.0885" contype="0" conaffinity="1" group="3" />
            <geom name="LM_foot" type="sphere" size="0.013" pos="0 0 -0.18" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
          </body>
        </body>
      </body>
      <body name="LR_coxa" pos="-0.1035 0.07 0" quat="0.5 0 0 0.866025">
        <inertial pos="0.03 0 0" mass="0.03" diaginertia="2.16e-06 1.872e-05 1.872e-05" />
        <joint name="LR_coxa_yaw" type="hinge" axis="0 0 1" range="-0.8 0.8" armature="0.01" damping="0.05" frictionloss="0.02" />
        <geom type="capsule" size="0.012 0.03" pos="0.03 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
        <body name="LR_femur" pos="0.06 0 0">
          <inertial pos="0.07 0 0" mass="0.05" diaginertia="3.6e-06 0.000113867 0.000113867" />
          <joint name="LR_femur_pitch" type="hinge" axis="0 -1 0" range="-1.2 1.5" armature="0.01" damping="0.05" frictionloss="0.02" />
          <geom type="capsule" size="0.012 0.06" pos="0.07 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
          <body name="LR_tibia" pos="0.14 0 0">
            <inertial pos="0 0 -0.115714" mass="0.07" diaginertia="3.656e-06 0.000283554 0.000283554" quat="0.707107 0 -0.707107 0" />
            <joint name="LR_tibia_pitch" type="hinge" axis="0 -1 0" range="-1.6 1.2" armature="0.01" damping="0.05" frictionloss="0.02" />
            <geom type="capsule" size="0.0096 0.0785" pos="0 0 -0.0885" contype="0" conaffinity="1" group="3" />
            <geom name="LR_foot" type="sphere" size="0.013" pos="0 0 -0.18" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
          </body>
        </body>
      </body>
      <body name="RF_coxa" pos="0.1035 -0.07 0" quat="0.866025 0 0 -0.5">
        <inertial pos="0.03 0 0" mass="0.03" diaginertia="2.16e-06 1.872e-05 1.872e-05" />
        <joint name="RF_coxa_yaw" type="hinge" axis="0 0 1" range="-0.8 0.8" armature="0.01" damping="0.05" frictionloss="0.02" />
        <geom type="capsule" size="0.012 0.03" pos="0.03 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
        <body name="RF_femur" pos="0.06 0 0">
          <inertial pos="0.07 0 0" mass="0.05" diaginertia="3.6e-06 0.000113867 0.000113867" />
          <joint name="RF_femur_pitch" type="hinge" axis="0 -1 0" range="-1.2 1.5" armature="0.01" damping="0.05" frictionloss="0.02" />
          <geom type="capsule" size="0.012 0.06" pos="0.07 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
          <body name="RF_tibia" pos="0.14 0 0">
            <inertial pos="0 0 -0.115714" mass="0.07" diaginertia="3.656e-06 0.000283554 0.000283554" quat="0.707107 0 -0.707107 0" />
            <joint name="RF_tibia_pitch" type="hinge" axis="0 -1 0" range="-1.6 1.2" armature="0.01" damping="0.05" frictionloss="0.02" />
            <geom type="capsule" size="0.0096 0.0785" pos="0 0 -0.0885" contype="0" conaffinity="1" group="3" />
            <geom name="RF_foot" type="sphere" size="0.013" pos="0 0 -0.18" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
          </body>
        </body>
      </body>
      <body name="RM_coxa" pos="0 -0.07 0" quat="0.707107 0 0 -0.707107">
        <inertial pos="0.03 0 0" mass="0.03" diaginertia="2.16e-06 1.872e-05 1.872e-05" />
        <joint name="RM_coxa_yaw" type="hinge" axis="0 0 1" range="-0.8 0.8" armature="0.01" damping="0.05" frictionloss="0.02" />
        <geom type="capsule" size="0.012 0.03" pos="0.03 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
        <body name="RM_femur" pos="0.06 0 0">
          <inertial pos="0.07 0 0" mass="0.05" diaginertia="3.6e-06 0.000113867 0.000113867" />
          <joint name="RM_femur_pitch" type="hinge" axis="0 -1 0" range="-1.2 1.5" armature="0.01" damping="0.05" frictionloss="0.02" />
          <geom type="capsule" size="0.012 0.06" pos="0.07 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
          <body name="RM_tibia" pos="0.14 0 0">
            <inertial pos="0 0 -0.115714" mass="0.07" diaginertia="3.656e-06 0.000283554 0.000283554" quat="0.707107 0 -0.707107 0" />
            <joint name="RM_tibia_pitch" type="hinge" axis="0 -1 0" range="-1.6 1.2" armature="0.01" damping="0.05" frictionloss="0.02" />
            <geom type="capsule" size="0.0096 0.0785" pos="0 0 -0.0885" contype="0" conaffinity="1" group="3" />
            <geom name="RM_foot" type="sphere" size="0.013" pos="0 0 -0.18" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
          </body>
        </body>
      </body>
      <body name="RR_coxa" pos="-0.1035 -0.07 0" quat="0.5 0 0 -0.866025">
        <inertial pos="0.03 0 0" mass="0.03" diaginertia="2.16e-06 1.872e-05 1.872e-05" />
        <joint name="RR_coxa_yaw" type="hinge" axis="0 0 1" range="-0.8 0.8" armature="0.01" damping="0.05" frictionloss="0.02" />
        <geom type="capsule" size="0.012 0.03" pos="0.03 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
        <body name="RR_femur" pos="0.06 0 0">
          <inertial pos="0.07 0 0" mass="0.05" diaginertia="3.6e-06 0.000113867 0.000113867" />
          <joint name="RR_femur_pitch" type="hinge" axis="0 -1 0" range="-1.2 1.5" armature="0.01" damping="0.05" frictionloss="0.02" />
          <geom type="capsule" size="0.012 0.06" pos="0.07 0 0" quat="0.707107 0 -0.707107 0" contype="0" conaffinity="1" group="3" />
          <body name="RR_tibia" pos="0.14 0 0">
            <inertial pos="0 0 -0.115714" mass="0.07" diaginertia="3.656e-06 0.000283554 0.000283554" quat="0.707107 0 -0.707107 0" />
            <joint name="RR_tibia_pitch" type="hinge" axis="0 -1 0" range="-1.6 1.2" armature="0.01" damping="0.05" frictionloss="0.02" />
            <geom type="capsule" size="0.0096 0.0785" pos="0 0 -0.0885" contype="0" conaffinity="1" group="3" />
            <geom name="RR_foot" type="sphere" size="0.013" pos="0 0 -0.18" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="LF_coxa_yaw" joint="LF_coxa_yaw" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-0.8 0.8" />
    <position name="LF_femur_pitch" joint="LF_femur_pitch" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-1.2 1.5" />
    <position name="LF_tibia_pitch" joint="LF_tibia_pitch" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-1.6 1.2" />
    <position name="LM_coxa_yaw" joint="LM_coxa_yaw" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-0.8 0.8" />
    <position name="LM_femur_pitch" joint="LM_femur_pitch" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-1.2 1.5" />
    <position name="LM_tibia_pitch" joint="LM_tibia_pitch" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-1.6 1.2" />
    <position name="LR_coxa_yaw" joint="LR_coxa_yaw" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-0.8 0.8" />
    <position name="LR_femur_pitch" joint="LR_femur_pitch" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-1.2 1.5" />
    <position name="LR_tibia_pitch" joint="LR_tibia_pitch" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-1.6 1.2" />
    <position name="RF_coxa_yaw" joint="RF_coxa_yaw" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-0.8 0.8" />
    <position name="RF_femur_pitch" joint="RF_femur_pitch" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-1.2 1.5" />
    <position name="RF_tibia_pitch" joint="RF_tibia_pitch" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-1.6 1.2" />
    <position name="RM_coxa_yaw" joint="RM_coxa_yaw" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-0.8 0.8" />
    <position name="RM_femur_pitch" joint="RM_femur_pitch" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-1.2 1.5" />
    <position name="RM_tibia_pitch" joint="RM_tibia_pitch" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-1.6 1.2" />
    <position name="RR_coxa_yaw" joint="RR_coxa_yaw" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-0.8 0.8" />
    <position name="RR_femur_pitch" joint="RR_femur_pitch" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-1.2 1.5" />
    <position name="RR_tibia_pitch" joint="RR_tibia_pitch" kp="30" kv="0.5" forcerange="-3 3" ctrlrange="-1.6 1.2" />
  </actuator>
</mujoco>
