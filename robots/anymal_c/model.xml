<mujoco model="anymal_c">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <asset>
    <mesh name="base" file="package://anymal_c_simple_description/meshes/base.dae" inertia="shell" />
    <mesh name="top_shell" file="package://anymal_c_simple_description/meshes/top_shell.dae" inertia="shell" />
    <mesh name="bottom_shell" file="package://anymal_c_simple_description/meshes/bottom_shell.dae" inertia="shell" />
    <mesh name="remote" file="package://anymal_c_simple_description/meshes/remote.dae" inertia="shell" />
    <mesh name="handle" file="package://anymal_c_simple_description/meshes/handle.dae" inertia="shell" />
    <mesh name="face" file="package://anymal_c_simple_description/meshes/face.dae" inertia="shell" />
    <mesh name="battery" file="package://anymal_c_simple_description/meshes/battery.dae" inertia="shell" />
    <mesh name="depth_camera" file="package://anymal_c_simple_description/meshes/depth_camera.dae" inertia="shell" />
    <mesh name="lidar_cage" file="package://anymal_c_simple_description/meshes/lidar_cage.dae" inertia="shell" />
    <mesh name="drive" file="package://anymal_c_simple_description/meshes/drive.dae" inertia="shell" />
    <mesh name="hatch" file="package://anymal_c_simple_description/meshes/hatch.dae" inertia="shell" />
    <mesh name="wide_angle_camera" file="package://anymal_c_simple_description/meshes/wide_angle_camera.dae" inertia="shell" />
    <mesh name="lidar" file="package://anymal_c_simple_description/meshes/lidar.dae" inertia="shell" />
    <mesh name="hip_l" file="package://anymal_c_simple_description/meshes/hip_l.dae" inertia="shell" />
    <mesh name="thigh" file="package://anymal_c_simple_description/meshes/thigh.dae" inertia="shell" />
    <mesh name="shank_l" file="package://anymal_c_simple_description/meshes/shank_l.dae" inertia="shell" />
    <mesh name="foot" file="package://anymal_c_simple_description/meshes/foot.dae" inertia="shell" />
    <mesh name="hip_r" file="package://anymal_c_simple_description/meshes/hip_r.dae" inertia="shell" />
    <mesh name="shank_r" file="package://anymal_c_simple_description/meshes/shank_r.dae" inertia="shell" />
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="base_inertia" pos="0 0 0.539104">
      <freejoint name="root" />
      <inertial pos="-0.0177939 -0.00017817 0.00850434" mass="26.3732" diaginertia="0.214513 1.78522 1.83585" quat="0.999829 -0.00175009 0.0181945 -0.00290486" />
      <geom type="box" size="0.29 0.07 0.09" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.09 0.09 0.0725" pos="0.2175 0.07 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.09 0.09 0.0725" pos="-0.2175 0.07 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.09 0.09 0.0725" pos="0.2175 -0.07 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.09 0.09 0.0725" pos="-0.2175 -0.07 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.055 0.07 0.09" pos="0.4695 0 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.09 0.09 0.055" pos="0.4695 0.07 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.09 0.09 0.055" pos="0.4695 -0.07 0" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.055 0.07 0.09" pos="-0.4695 0 0" quat="0 0 0 -1" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.09 0.09 0.055" pos="-0.4695 -0.07 0" quat="0 0.707107 0 -0.707107" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.09 0.09 0.055" pos="-0.4695 0.07 0" quat="0 0.707107 0 -0.707107" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.012 0.012 0.005" pos="0.2488 0.00835 0.05128" quat="0.707107 0 0 0.707107" contype="0" conaffinity="1" group="3" />
      <geom type="box" size="0.07 0.07 0.06" pos="-0.364 0 0.1335" contype="0" conaffinity="1" group="3" />
      <geom type="mesh" mesh="base" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="top_shell" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="bottom_shell" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="remote" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="handle" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="face" pos="0.4145 0 0" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="face" pos="-0.4145 0 0" quat="0 0 0 -1" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="battery" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="depth_camera" pos="0 0.07646 0.02905" quat="0.683013 -0.183013 0.183013 0.683013" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="depth_camera" pos="0 -0.07646 0.02905" quat="0.683013 0.183013 0.183013 -0.683013" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="lidar_cage" pos="-0.364 0 0.0735" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="drive" pos="0.2999 0.104 0" quat="0.258819 0.965926 0 0" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="drive" pos="0.2999 -0.104 0" quat="0.258819 -0.965926 0 0" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="drive" pos="-0.2999 0.104 0" quat="0 0 -0.965926 0.258819" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="drive" pos="-0.2999 -0.104 0" quat="0 0 0.965926 0.258819" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="hatch" pos="0.116 0 0.073" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="depth_camera" pos="0.46165 0 -0.0292" quat="0.965926 0 0.258819 0" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="wide_angle_camera" pos="0.513 0 0.01497" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="depth_camera" pos="-0.46165 0 -0.0292" quat="0 0.258819 0 -0.965926" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="wide_angle_camera" pos="-0.513 0 0.01497" quat="0 0 0 -1" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="lidar" pos="-0.364 0 0.1422" quat="0.707107 0 0 -0.707107" contype="0" conaffinity="0" group="2" mass="0" />
      <body name="LF_HIP" pos="0.2999 0.104 0" quat="0.258819 0.965926 0 0">
        <inertial pos="0.0566606 -0.015294 -0.00829784" mass="2.781" diaginertia="0.00329081 0.00491868 0.00585729" quat="0.982272 0.18615 0.0215129 -0.00516219" />
        <joint name="LF_HAA" type="hinge" axis="1 0 0" range="-0.72 0.49" armature="0.01" />
        <geom type="capsule" size="0.05 0.02" pos="0.0599 -0.0119598 -0.006905" quat="0.353553 0.612372 -0.612372 0.353553" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip_l" quat="0.258819 -0.965926 0 0" contype="0" conaffinity="0" group="2" mass="0" />
        <geom type="mesh" mesh="drive" pos="0.0599 -0.0725816 -0.041905" quat="0.183013 -0.683013 0.683013 0.183013" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="LF_THIGH" pos="0.0599 -0.0725816 -0.041905" quat="0.183013 -0.683013 0.683013 0.183013">
          <inertial pos="0.0308147 4.64995e-05 -0.245696" mass="3.071" diaginertia="0.00418465 0.0298943 0.03025" quat="0.64524 0.0558931 -0.759309 0.0631798" />
          <joint name="LF_HFE" type="hinge" axis="1 0 0" range="-9.42478 9.42478" armature="0.01" />
          <geom type="box" size="0.065 0.065 0.04" pos="0.04 0 0" quat="0.5 0.5 -0.5 -0.5" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.0375 0.03 0.141314" pos="0.03 0 -0.141314" quat="0.707107 0 0 -0.707107" contype="0" conaffinity="1" group="3" />
          <geom type="capsule" size="0.05 0.02" pos="0.0303 0 -0.285" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh" quat="0.707107 0 0 -0.707107" contype="0" conaffinity="0" group="2" mass="0" />
          <geom type="mesh" mesh="drive" pos="0.1003 0 -0.285" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="LF_SHANK" pos="0.1003 0 -0.285">
            <inertial pos="0.005462 -0.0612528 -0.0806598" mass="0.58842" diaginertia="0.00111927 0.00923838 0.0101637" quat="0.701364 -0.0999467 -0.702856 0.0639661" />
            <joint name="LF_KFE" type="hinge" axis="1 0 0" range="-9.42478 9.42478" armature="0.01" />
            <geom type="box" size="0.06 0.06 0.02" pos="0.02 0 0" quat="0.5 0.5 -0.5 -0.5" contype="0" conaffinity="1" group="3" />
            <geom type="box" size="0.057499 0.03375 0.02" pos="0.02 -0.057499 0" quat="0.5 0.5 -0.5 -0.5" contype="0" conaffinity="1" group="3" />
            <geom name="LF_FOOT" type="sphere" size="0.03" pos="0.010055 -0.0967713 -0.316953" quat="0.707107 0 0 -0.707107" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="shank_l" quat="0.707107 0 0 -0.707107" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="foot" pos="0.01305 -0.08795 -0.33797" quat="0.382683 0 0 -0.92388" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="RF_HIP" pos="0.2999 -0.104 0" quat="0.258819 -0.965926 0 0">
        <inertial pos="0.0567633 0.015294 -0.00829784" mass="2.781" diaginertia="0.00329064 0.0049205 0.00585928" quat="0.982268 -0.186128 -0.0219153 -0.0051302" />
        <joint name="RF_HAA" type="hinge" axis="1 0 0" range="-0.49 0.72" armature="0.01" />
        <geom type="capsule" size="0.05 0.02" pos="0.0599 0.0119598 -0.006905" quat="0.353553 -0.612372 -0.612372 -0.353553" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip_r" quat="0.258819 0.965926 0 0" contype="0" conaffinity="0" group="2" mass="0" />
        <geom type="mesh" mesh="drive" pos="0.0599 0.0725816 -0.041905" quat="0.183013 0.683013 0.683013 -0.183013" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="RF_THIGH" pos="0.0599 0.0725816 -0.041905" quat="0.183013 0.683013 0.683013 -0.183013">
          <inertial pos="0.0308147 4.64995e-05 -0.245696" mass="3.071" diaginertia="0.00418451 0.0298933 0.0302511" quat="0.644957 0.0590814 -0.759039 0.0663326" />
          <joint name="RF_HFE" type="hinge" axis="-1 0 0" range="-9.42478 9.42478" armature="0.01" />
          <geom type="box" size="0.065 0.065 0.04" pos="0.04 0 0" quat="0.5 0.5 0.5 0.5" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.0375 0.03 0.141314" pos="0.03 0 -0.141314" quat="0.707107 0 0 0.707107" contype="0" conaffinity="1" group="3" />
          <geom type="capsule" size="0.05 0.02" pos="0.0303 0 -0.285" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh" quat="0.707107 0 0 -0.707107" contype="0" conaffinity="0" group="2" mass="0" />
          <geom type="mesh" mesh="drive" pos="0.1003 0 -0.285" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="RF_SHANK" pos="0.1003 0 -0.285">
            <inertial pos="0.005462 0.0612528 -0.0806598" mass="0.58842" diaginertia="0.00111927 0.00923838 0.0101637" quat="0.701364 0.0999467 -0.702856 -0.0639661" />
            <joint name="RF_KFE" type="hinge" axis="-1 0 0" range="-9.42478 9.42478" armature="0.01" />
            <geom type="box" size="0.06 0.06 0.02" pos="0.02 0 0" quat="0.5 0.5 0.5 0.5" contype="0" conaffinity="1" group="3" />
            <geom type="box" size="0.057499 0.03375 0.02" pos="0.02 0.057499 0" quat="0.5 0.5 0.5 0.5" contype="0" conaffinity="1" group="3" />
            <geom name="RF_FOOT" type="sphere" size="0.03" pos="0.010055 0.0967713 -0.316953" quat="0.707107 0 0 0.707107" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="shank_r" quat="0.707107 0 0 0.707107" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="foot" pos="0.01305 0.08795 -0.33797" quat="0.382683 0 0 0.92388" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="LH_HIP" pos="-0.2999 0.104 0" quat="0 0 -0.965926 0.258819">
        <inertial pos="0.0567633 0.015294 -0.00829784" mass="2.781" diaginertia="0.00329064 0.0049205 0.00585928" quat="0.982268 -0.186128 -0.0219153 -0.0051302" />
        <joint name="LH_HAA" type="hinge" axis="-1 0 0" range="-0.72 0.49" armature="0.01" />
        <geom type="capsule" size="0.05 0.02" pos="0.0599 0.0119598 -0.006905" quat="0.353553 -0.612372 -0.612372 -0.353553" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip_r" quat="0.258819 0.965926 0 0" contype="0" conaffinity="0" group="2" mass="0" />
        <geom type="mesh" mesh="drive" pos="0.0599 0.0725816 -0.041905" quat="0.183013 0.683013 0.683013 -0.183013" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="LH_THIGH" pos="0.0599 0.0725816 -0.041905" quat="0.183013 0.683013 0.683013 -0.183013">
          <inertial pos="0.0308147 4.64995e-05 -0.245696" mass="3.071" diaginertia="0.00418451 0.0298933 0.0302511" quat="0.644957 0.0590814 -0.759039 0.0663326" />
          <joint name="LH_HFE" type="hinge" axis="1 0 0" range="-9.42478 9.42478" armature="0.01" />
          <geom type="box" size="0.065 0.065 0.04" pos="0.04 0 0" quat="0.5 0.5 -0.5 -0.5" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.0375 0.03 0.141314" pos="0.03 0 -0.141314" quat="0.707107 0 0 -0.707107" contype="0" conaffinity="1" group="3" />
          <geom type="capsule" size="0.05 0.02" pos="0.0303 0 -0.285" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh" quat="0.707107 0 0 -0.707107" contype="0" conaffinity="0" group="2" mass="0" />
          <geom type="mesh" mesh="drive" pos="0.1003 0 -0.285" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="LH_SHANK" pos="0.1003 0 -0.285">
            <inertial pos="0.005462 0.0612528 -0.0806598" mass="0.58842" diaginertia="0.00111927 0.00923838 0.0101637" quat="0.701364 0.0999467 -0.702856 -0.0639661" />
            <joint name="LH_KFE" type="hinge" axis="1 0 0" range="-9.42478 9.42478" armature="0.01" />
            <geom type="box" size="0.06 0.06 0.02" pos="0.02 0 0" quat="0.5 0.5 -0.5 -0.5" contype="0" conaffinity="1" group="3" />
            <geom type="box" size="0.057499 0.03375 0.02" pos="0.02 0.057499 0" quat="0.5 0.5 -0.5 -0.5" contype="0" conaffinity="1" group="3" />
            <geom name="LH_FOOT" type="sphere" size="0.03" pos="0.010055 0.0967713 -0.316953" quat="0.707107 0 0 -0.707107" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="shank_r" quat="0.707107 0 0 0.707107" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="foot" pos="0.01305 0.08795 -0.33797" quat="0.382683 0 0 0.92388" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
      <body name="RH_HIP" pos="-0.2999 -0.104 0" quat="0 0 0.965926 0.258819">
        <inertial pos="0.0566606 -0.015294 -0.00829784" mass="2.781" diaginertia="0.00329081 0.00491868 0.00585729" quat="0.982272 0.18615 0.0215129 -0.00516219" />
        <joint name="RH_HAA" type="hinge" axis="-1 0 0" range="-0.49 0.72" armature="0.01" />
        <geom type="capsule" size="0.05 0.02" pos="0.0599 -0.0119598 -0.006905" quat="0.353553 0.612372 -0.612372 0.353553" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip_l" quat="0.258819 -0.965926 0 0" contype="0" conaffinity="0" group="2" mass="0" />
        <geom type="mesh" mesh="drive" pos="0.0599 -0.0725816 -0.041905" quat="0.183013 -0.683013 0.683013 0.183013" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="RH_THIGH" pos="0.0599 -0.0725816 -0.041905" quat="0.183013 -0.683013 0.683013 0.183013">
          <inertial pos="0.0308147 4.64995e-05 -0.245696" mass="3.071" diaginertia="0.00418465 0.0298943 0.03025" quat="0.64524 0.0558931 -0.759309 0.0631798" />
          <joint name="RH_HFE" type="hinge" axis="-1 0 0" range="-9.42478 9.42478" armature="0.01" />
          <geom type="box" size="0.065 0.065 0.04" pos="0.04 0 0" quat="0.5 0.5 0.5 0.5" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.0375 0.03 0.141314" pos="0.03 0 -0.141314" quat="0.707107 0 0 0.707107" contype="0" conaffinity="1" group="3" />
          <geom type="capsule" size="0.05 0.02" pos="0.0303 0 -0.285" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="thigh" quat="0.707107 0 0 -0.707107" contype="0" conaffinity="0" group="2" mass="0" />
          <geom type="mesh" mesh="drive" pos="0.1003 0 -0.285" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="RH_SHANK" pos="0.1003 0 -0.285">
            <inertial pos="0.005462 -0.0612528 -0.0806598" mass="0.58842" diaginertia="0.00111927 0.00923838 0.0101637" quat="0.701364 -0.0999467 -0.702856 0.0639661" />
            <joint name="RH_KFE" type="hinge" axis="-1 0 0" range="-9.42478 9.42478" armature="0.01" />
            <geom type="box" size="0.06 0.06 0.02" pos="0.02 0 0" quat="0.5 0.5 0.5 0.5" contype="0" conaffinity="1" group="3" />
            <geom type="box" size="0.057499 0.03375 0.02" pos="0.02 -0.057499 0" quat="0.5 0.5 0.5 0.5" contype="0" conaffinity="1" group="3" />
            <geom name="RH_FOOT" type="sphere" size="0.03" pos="0.010055 -0.0967713 -0.316953" quat="0.707107 0 0 0.707107" contype="0" conaffinity="1" condim="6" friction="0.8 0.02 0.01" group="3" />
            <geom type="mesh" mesh="shank_l" quat="0.707107 0 0 -0.707107" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="foot" pos="0.01305 -0.08795 -0.33797" quat="0.382683 0 0 -0.92388" contype="0" conaffinity="0" group="2" mass="0" />
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="LF_HAA" joint="LF_HAA" kp="80" kv="2" forcerange="-80 80" ctrlrange="-0.72 0.49" />
    <position name="LF_HFE" joint="LF_HFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42478 9.42478" />
    <position name="LF_KFE" joint="LF_KFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42478 9.42478" />
    <position name="RF_HAA" joint="RF_HAA" kp="80" kv="2" forcerange="-80 80" ctrlrange="-0.49 0.72" />
    <position name="RF_HFE" joint="RF_HFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42478 9.42478" />
    <position name="RF_KFE" joint="RF_KFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42478 9.42478" />
    <position name="LH_HAA" joint="LH_HAA" kp="80" kv="2" forcerange="-80 80" ctrlrange="-0.72 0.49" />
    <position name="LH_HFE" joint="LH_HFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42478 9.42478" />
    <position name="LH_KFE" joint="LH_KFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42478 9.42478" />
    <position name="RH_HAA" joint="RH_HAA" kp="80" kv="2" forcerange="-80 80" ctrlrange="-0.49 0.72" />
    <position name="RH_HFE" joint="RH_HFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42478 9.42478" />
    <position name="RH_KFE" joint="RH_KFE" kp="80" kv="2" forcerange="-80 80" ctrlrange="-9.42478 9.42478" />
  </actuator>
</mujoco>
