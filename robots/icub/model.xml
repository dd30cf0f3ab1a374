<mujoco model="icub">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <asset>
    <mesh name="icub_root_link" file="package://icub_description/meshes/upmc/visual/icub_root_link.dae" inertia="shell" />
    <mesh name="icub_l_hip_1" file="package://icub_description/meshes/upmc/visual/icub_l_hip_1.dae" inertia="shell" />
    <mesh name="icub_l_hip_2" file="package://icub_description/meshes/upmc/visual/icub_l_hip_2.dae" inertia="shell" />
    <mesh name="icub_l_thigh" file="package://icub_description/meshes/upmc/visual/icub_l_thigh.dae" inertia="shell" />
    <mesh name="icub_l_shank" file="package://icub_description/meshes/upmc/visual/icub_l_shank.dae" inertia="shell" />
    <mesh name="icub_l_ankle_1" file="package://icub_description/meshes/upmc/visual/icub_l_ankle_1.dae" inertia="shell" />
    <mesh name="icub_l_foot" file="package://icub_description/meshes/upmc/visual/icub_l_foot.dae" inertia="shell" />
    <mesh name="icub_r_hip_1" file="package://icub_description/meshes/upmc/visual/icub_r_hip_1.dae" inertia="shell" />
    <mesh name="icub_r_hip_2" file="package://icub_description/meshes/upmc/visual/icub_r_hip_2.dae" inertia="shell" />
    <mesh name="icub_r_thigh" file="package://icub_description/meshes/upmc/visual/icub_r_thigh.dae" inertia="shell" />
    <mesh name="icub_r_shank" file="package://icub_description/meshes/upmc/visual/icub_r_shank.dae" inertia="shell" />
    <mesh name="icub_r_ankle_1" file="package://icub_description/meshes/upmc/visual/icub_r_ankle_1.dae" inertia="shell" />
    <mesh name="icub_r_foot" file="package://icub_description/meshes/upmc/visual/icub_r_foot.dae" inertia="shell" />
    <mesh name="icub_lap_belt_1" file="package://icub_description/meshes/upmc/visual/icub_lap_belt_1.dae" inertia="shell" />
    <mesh name="icub_chest" file="package://icub_description/meshes/upmc/visual/icub_chest.dae" inertia="shell" />
    <mesh name="icub_neck_1" file="package://icub_description/meshes/upmc/visual/icub_neck_1.dae" inertia="shell" />
    <mesh name="icub_neck_2" file="package://icub_description/meshes/upmc/visual/icub_neck_2.dae" inertia="shell" />
    <mesh name="icub_head" file="package://icub_description/meshes/upmc/visual/icub_head.dae" inertia="shell" />
    <mesh name="icub_l_shoulder_1" file="package://icub_description/meshes/upmc/visual/icub_l_shoulder_1.dae" inertia="shell" />
    <mesh name="icub_l_shoulder_2" file="package://icub_description/meshes/upmc/visual/icub_l_shoulder_2.dae" inertia="shell" />
    <mesh name="icub_l_arm" file="package://icub_description/meshes/upmc/visual/icub_l_arm.dae" inertia="shell" />
    <mesh name="icub_l_forearm" file="package://icub_description/meshes/upmc/visual/icub_l_forearm.dae" inertia="shell" />
    <mesh name="icub_l_hand" file="package://icub_description/meshes/upmc/visual/icub_l_hand.dae" inertia="shell" />
    <mesh name="icub_r_shoulder_1" file="package://icub_description/meshes/upmc/visual/icub_r_shoulder_1.dae" inertia="shell" />
    <mesh name="icub_r_shoulder_2" file="package://icub_description/meshes/upmc/visual/icub_r_shoulder_2.dae" inertia="shell" />
    <mesh name="icub_r_arm" file="package://icub_description/meshes/upmc/visual/icub_r_arm.dae" inertia="shell" />
    <mesh name="icub_r_forearm" file="package://icub_description/meshes/upmc/visual/icub_r_forearm.dae" inertia="shell" />
    <mesh name="icub_r_hand" file="package://icub_description/meshes/upmc/visual/icub_r_hand.dae" inertia="shell" />
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="base_link" pos="0 0 0.593888">
      <freejoint name="root" />
      <inertial pos="0 0 0" mass="4.72" diaginertia="1e-06 1e-06 2e-06" quat="0.364705 0.880476 -0.115917 -0.279848" />
      <geom type="box" size="0.0319999 0.0235002 0.057215" pos="0.00599994 -3.6732e-07 -0.1" contype="0" conaffinity="1" group="3" />
      <geom type="mesh" mesh="icub_root_link" quat="0.707105 -0.707108 0 0" contype="0" conaffinity="0" group="2" mass="0" />
      <body name="l_hip_1" pos="0 -0.0681 -0.1199" quat="9.38184e-07 0.707108 9.38187e-07 -0.707105">
        <inertial pos="0 -0.0782 0" mass="0.754" diaginertia="0.00034643 0.000471055 0.000510385" quat="0.00986509 -0.701212 -0.71269 0.016644" />
        <joint name="l_hip_pitch" type="hinge" axis="0 -1 0" range="-0.767945 2.30383" armature="0.01" damping="1" />
        <geom type="box" size="0.0351536 0.00649995 0.0351075" pos="0 -0.0375 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="icub_l_hip_1" quat="0.707105 0 0.707108 0" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="l_hip_2" quat="9.38184e-07 0.707108 -9.38187e-07 0.707105">
          <inertial pos="0 0 0.03045" mass="0.526" diaginertia="0.000293681 0.000562021 0.000738049" quat="0.489866 -0.489721 -0.510146 -0.509859" />
          <joint name="l_hip_roll" type="hinge" axis="1 0 0" range="-2.07694 0.296706" armature="0.01" damping="1" />
          <geom type="box" size="0.0286404 0.0375 0.0286403" pos="-2.98022e-08 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="icub_l_hip_2" quat="9.38184e-07 0.707108 -9.38187e-07 0.707105" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="l_upper_leg" quat="0.707105 -0.707108 0 0">
            <inertial pos="0.00144 -0.15943 -0.00039" mass="2.175" diaginertia="0.00142207 0.00755397 0.0075919" quat="0.516418 0.488636 0.48636 0.507939" />
            <joint name="l_hip_yaw" type="hinge" axis="0 1 0" range="-1.37881 1.37881" armature="0.01" damping="1" />
            <geom type="box" size="0.0586598 0.127151 0.0511988" pos="0.00744531 -0.12715 -0.00188312" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="icub_l_thigh" quat="2.59734e-06 -0.707108 2.59735e-06 0.707105" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="l_lower_leg" pos="0 -0.2236 0" quat="9.38184e-07 0.707105 0.707108 9.38187e-07">
              <inertial pos="-0.1071 0.00182 0.00211" mass="1.264" diaginertia="0.000987755 0.00420882 0.00446057" quat="0.700758 0.712829 0.0122351 0.0257524" />
              <joint name="l_knee" type="hinge" axis="0 0 -1" range="-2.18166 0.401426" armature="0.01" damping="1" />
              <geom type="box" size="0.122311 0.0517388 0.048049" pos="-0.0906886 0.0125697 0.00247729" contype="0" conaffinity="1" group="3" />
              <geom type="mesh" mesh="icub_l_shank" pos="0 2.28232e-12 2.2823e-12" quat="0.5 0.500002 0.499996 0.500002" contype="0" conaffinity="0" group="2" mass="0" />
              <body name="l_ankle_1" pos="-0.213 0 0" quat="0.707105 -0.707108 0 0">
                <inertial pos="-0.0054 0.00163 0.0172" mass="0.746" diaginertia="0.000307391 0.000638138 0.000689358" quat="0.500886 -0.430763 -0.540333 -0.52115" />
                <joint name="l_ankle_pitch" type="hinge" axis="0 -1 0" range="-0.733038 0.366519" armature="0.01" damping="1" />
                <geom type="box" size="0.022635 0.0226352 0.0315001" pos="0 -5.54343e-12 4.56936e-12" contype="0" conaffinity="1" group="3" />
                <geom type="mesh" mesh="icub_l_ankle_1" pos="0 -5.54343e-12 4.45647e-12" quat="0.707105 0.707108 1.08262e-11 0" contype="0" conaffinity="0" group="2" mass="0" />
                <body name="l_ankle_2" quat="0.707105 0 -0.707108 0">
                  <inertial pos="0.0190766 -0.000423192 0.0230984" mass="0.861" diaginertia="0.00151965 0.00359414 0.00456622" quat="0.388044 -0.38526 -0.596587 -0.587435" />
                  <joint name="l_ankle_roll" type="hinge" axis="1 0 0" range="-0.418879 0.418879" armature="0.01" damping="1" />
                  <geom name="l_sole" type="box" size="0.0782352 0.0315127 0.01" pos="0.0307537 -0.000513726 0.0360356" quat="0.031688 -0.00634588 0.999477 0.000665023" contype="0" conaffinity="1" condim="3" friction="0.8 0.005 0.0001" group="3" />
                  <geom type="mesh" mesh="icub_l_foot" pos="0 -5.54343e-12 0" quat="0.499998 -0.500002 0.5 0.5" contype="0" conaffinity="0" group="2" mass="0" />
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="r_hip_1" pos="0 0.0681 -0.1199" quat="0.707105 0 0.707108 0">
        <inertial pos="0 -0.0782 0" mass="0.754" diaginertia="1e-06 1e-06 1e-06" />
        <joint name="r_hip_pitch" type="hinge" axis="0 1 0" range="-0.767945 2.30383" armature="0.01" damping="1" />
        <geom type="box" size="0.0351536 0.00650011 0.0351074" pos="-8.22614e-08 -0.0375 1.1387e-07" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="icub_r_hip_1" quat="2.23686e-06 0.707107 3.60488e-07 0.707107" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="r_hip_2" quat="0.707105 0 0.707108 0">
          <inertial pos="0 0 0.03045" mass="0.526" diaginertia="1e-06 1e-06 1e-06" />
          <joint name="r_hip_roll" type="hinge" axis="-1 0 0" range="-2.07694 0.296706" armature="0.01" damping="1" />
          <geom type="box" size="0.0286403 0.0375 0.0286403" pos="2.98019e-08 0 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="icub_r_hip_2" quat="0.707105 3.60858e-12 -0.707108 3.60857e-12" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="r_upper_leg" quat="0.707105 -0.707108 0 0">
            <inertial pos="0.00144 -0.15943 0.00039" mass="2.175" diaginertia="1e-06 1e-06 1e-06" quat="0.498335 -0.50166 -0.50166 -0.498335" />
            <joint name="r_hip_yaw" type="hinge" axis="0 -1 0" range="-1.37881 1.37881" armature="0.01" damping="1" />
            <geom type="box" size="0.0586595 0.127151 0.0511988" pos="0.0074448 -0.127151 0.00188309" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="icub_r_thigh" quat="0.707105 0 -0.707108 0" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="r_lower_leg" pos="0 -0.2236 0" quat="9.38184e-07 0.707105 0.707108 9.38187e-07">
              <inertial pos="-0.1071 0.00182 -0.00211" mass="1.264" diaginertia="1e-06 1e-06 1e-06" quat="0.630492 0.261158 0.675302 0.279719" />
              <joint name="r_knee" type="hinge" axis="0 0 -1" range="-2.18166 0.401426" armature="0.01" damping="1" />
              <geom type="box" size="0.122312 0.0517388 0.0480486" pos="-0.0906886 0.0125697 -0.00247753" contype="0" conaffinity="1" group="3" />
              <geom type="mesh" mesh="icub_r_shank" pos="0 2.28232e-12 0" quat="0.5 0.500002 0.499996 0.500002" contype="0" conaffinity="0" group="2" mass="0" />
              <body name="r_ankle_1" pos="-0.213 0 0" quat="0.707105 0.707108 0 0">
                <inertial pos="-0.0054 0.00163 -0.0172" mass="0.746" diaginertia="1e-06 1e-06 1e-06" quat="0.36505 -0.324037 -0.598234 -0.635496" />
                <joint name="r_ankle_pitch" type="hinge" axis="0 1 0" range="-0.733038 0.366519" armature="0.01" damping="1" />
                <geom type="box" size="0.022635 0.0226352 0.0315001" pos="0 -1.13502e-12 -4.45647e-12" contype="0" conaffinity="1" group="3" />
                <geom type="mesh" mesh="icub_r_ankle_1" pos="0 -1.08717e-12 -4.45647e-12" quat="0.707105 -0.707108 -7.21756e-12 -3.60868e-12" contype="0" conaffinity="0" group="2" mass="0" />
                <body name="r_ankle_2" quat="9.38184e-07 -0.707108 9.38187e-07 0.707105">
                  <inertial pos="0.0190766 0.000423192 0.0230984" mass="0.861" diaginertia="0.00151965 0.00359413 0.00456622" quat="0.38526 -0.388043 -0.587436 -0.596588" />
                  <joint name="r_ankle_roll" type="hinge" axis="-1 0 0" range="-0.418879 0.418879" armature="0.01" damping="1" />
                  <geom name="r_sole" type="box" size="0.0782352 0.031513 0.01" pos="0.0307537 0.000513579 0.0360372" quat="0.0316993 0.00634768 0.999477 -0.000661952" contype="0" conaffinity="1" condim="3" friction="0.8 0.005 0.0001" group="3" />
                  <geom type="mesh" mesh="icub_r_foot" pos="0 1.08717e-12 0" quat="0.499998 0.500002 0.5 -0.5" contype="0" conaffinity="0" group="2" mass="0" />
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="torso_1" quat="9.38184e-07 0.707108 -9.38187e-07 0.707105">
        <inertial pos="0 0 0" mass="0.1" diaginertia="0.000451763 0.00114364 0.001236" quat="0.999523 -1.22261e-05 -2.51371e-05 0.0308813" />
        <joint name="torso_pitch" type="hinge" axis="0 1 0" range="-0.383972 1.46608" armature="0.01" damping="1" />
        <geom type="box" size="0.0500427 0.108311 0.110092" pos="-0.0173849 -5.81235e-05 0.0337938" quat="0.631833 0.640447 -0.308702 0.308735" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="icub_lap_belt_1" quat="3.67321e-06 -1 0 2.55157e-12" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="torso_2" pos="0.032 0 0" quat="0.499998 0.5 -0.500002 -0.5">
          <inertial pos="0 0 0" mass="0.1" diaginertia="0.00052876 0.00180504 0.002031" quat="0.707678 0.706252 0.0145906 -0.0136647" />
          <joint name="torso_roll" type="hinge" axis="0 1 0" range="-0.680678 0.680678" armature="0.01" damping="1" />
          <body name="chest" pos="0 -0.0055 0" quat="0.499998 -0.5 0.500002 -0.5">
            <inertial pos="-0.00158692 0.13013 2.81834e-08" mass="6.44687" diaginertia="0.0721331 0.083665 0.136043" quat="0.693032 0.188732 -0.683438 -0.130385" />
            <joint name="torso_yaw" type="hinge" axis="0 -1 0" range="-1.02974 1.02974" armature="0.01" damping="1" />
            <geom type="box" size="0.0933953 0.0913668 0.0948894" pos="-0.0182378 0.107594 -2.1599e-07" contype="0" conaffinity="1" group="3" />
            <geom type="box" size="0.0138581 0.0138581 0.0385" pos="-0.00319 0.1933 2.02036e-08" quat="0.392847 -0.392846 -0.58794 -0.587937" contype="0" conaffinity="1" group="3" />
            <geom type="box" size="0.0138581 0.0138581 0.0165" pos="-0.00319022 0.2263 -6.61163e-08" quat="3.10426e-06 0.831473 -0.555566 -2.72754e-06" contype="0" conaffinity="1" group="3" />
            <geom type="box" size="0.105799 0.0915724 0.0910932" pos="-0.0184538 0.323532 -7.24191e-08" quat="3.6732e-06 -3.67321e-06 -6.7463e-12 -1" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="icub_chest" pos="-0.0055 0 0" quat="0.707105 0 -0.707108 0" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="icub_neck_1" pos="-0.00319 0.1933 2.02036e-08" quat="1 -1.8366e-06 -3.37311e-12 1.83661e-06" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="icub_neck_2" pos="-0.00319021 0.2263 -6.61163e-08" quat="0.499998 0.5 0.500004 0.499998" contype="0" conaffinity="0" group="2" mass="0" />
            <geom type="mesh" mesh="icub_head" pos="-0.00219021 0.2263 3.30602e-08" quat="2.59734e-06 0.707105 2.59734e-06 -0.707108" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="l_shoulder_1" pos="0.00525 0.1433 -0.11026" quat="0.560984 0.430459 0.430461 0.560986">
              <inertial pos="-5e-06 0.0187 -0.00119" mass="0.189" diaginertia="9.33099e-06 5.4421e-05 5.4862e-05" quat="0.0001293 -0.707036 -0.707177 -0.000134714" />
              <joint name="l_shoulder_pitch" type="hinge" axis="0 -1 0" range="-1.65806 0.0872665" armature="0.01" damping="1" />
              <geom type="box" size="0.0286403 0.0054999 0.0286403" pos="0 0.037045 -0.00521101" contype="0" conaffinity="1" group="3" />
              <geom type="mesh" mesh="icub_l_shoulder_1" pos="0 0.109285 -0.00521101" quat="0.707105 0 0.707108 0" contype="0" conaffinity="0" group="2" mass="0" />
              <body name="l_shoulder_2" quat="0.499998 0.5 -0.500002 -0.5">
                <inertial pos="9.4e-05 -0.00627 0.0166" mass="0.179" diaginertia="6.90037e-05 0.000113192 0.000137205" quat="0.330274 0.621763 0.332087 0.627732" />
                <joint name="l_shoulder_roll" type="hinge" axis="0 1 0" range="0 2.80649" armature="0.01" damping="1" />
                <geom type="box" size="0.0277164 0.0277164 0.0294999" pos="-0.00154529 -0.00521101 -1.05378e-08" quat="0.69352 0.69352 0.137951 -0.137951" contype="0" conaffinity="1" group="3" />
                <geom type="mesh" mesh="icub_l_shoulder_2" pos="-0.00154529 -0.00521101 -1.11181e-12" quat="0.499998 0.500002 0.5 -0.5" contype="0" conaffinity="0" group="2" mass="0" />
                <body name="l_shoulder_3" quat="0.793352 0 0 0.608763">
                  <inertial pos="0.01321 -6.4e-05 0.08938" mass="0.884" diaginertia="0.00032852 0.000740928 0.000758214" quat="0.7574 -0.0298682 -0.65149 -0.0318548" />
                  <joint name="l_shoulder_yaw" type="hinge" axis="0 0 1" range="-0.645772 1.74533" armature="0.01" damping="1" />
                  <geom type="box" size="0.0346937 0.0452908 0.080512" pos="-0.00820158 -0.00116519 0.080037" quat="0.00900062 -0.793479 0.608524 0.00309143" contype="0" conaffinity="1" group="3" />
                  <geom type="mesh" mesh="icub_l_arm" pos="-0.0054334 0.000143922 0" quat="0.560984 -0.560986 0.430461 -0.430459" contype="0" conaffinity="0" group="2" mass="0" />
                  <body name="l_elbow_1" pos="0.015 0 0.15228">
                    <inertial pos="-0.0147488 0.00173622 0.101432" mass="0.912" diaginertia="0.000386726 0.00495077 0.00516568" quat="0.536595 -0.483725 -0.527629 -0.44686" />
                    <joint name="l_elbow" type="hinge" axis="0 1 0" range="0.0959931 1.85005" armature="0.01" damping="1" />
                    <geom type="box" size="0.0325998 0.0700001 0.0397637" pos="-0.0401554 8.75526e-05 0.0699999" quat="0.499998 0.5 -0.500002 -0.5" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0345 0.012 0.0324999" pos="-0.035434 0.000144049 0.1718" quat="0.5 0.499998 -0.5 0.500002" contype="0" conaffinity="1" group="3" />
                    <geom type="mesh" mesh="icub_l_forearm" pos="-0.0354334 0.000143997 -7.50573e-08" quat="0.707104 -0.707109 1.29868e-06 -3.89603e-06" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="icub_l_hand" pos="-0.0354339 0.000143922 0.1373" quat="0.5 0.499998 -0.5 0.500002" contype="0" conaffinity="0" group="2" mass="0" />
                  </body>
                </body>
              </body>
            </body>
            <body name="r_shoulder_1" pos="0.00525 0.1433 0.11026" quat="0.560984 -0.430459 -0.430461 0.560986">
              <inertial pos="5e-06 0.0187 0.00119" mass="0.189" diaginertia="2.41995e-05 0.000113201 0.000123" quat="0.511675 0.487937 0.511784 0.48804" />
              <joint name="r_shoulder_pitch" type="hinge" axis="0 1 0" range="-1.65806 0.0872665" armature="0.01" damping="1" />
              <geom type="box" size="0.0055 0.0286403 0.0286403" pos="-0.07224 0.109285 0.00521101" contype="0" conaffinity="1" group="3" />
              <geom type="mesh" mesh="icub_r_shoulder_1" pos="0 0.109285 0.00521101" quat="0.499998 -0.500002 0.5 0.5" contype="0" conaffinity="0" group="2" mass="0" />
              <body name="r_shoulder_2" quat="0.499998 -0.5 0.500002 -0.5">
                <inertial pos="-9.4e-05 -0.00627 -0.0166" mass="0.179" diaginertia="6.88999e-05 0.000113396 0.000137004" quat="0.626697 0.332924 0.623433 0.328243" />
                <joint name="r_shoulder_roll" type="hinge" axis="0 -1 0" range="0 2.80649" armature="0.01" damping="1" />
                <geom type="box" size="0.0277164 0.0277164 0.0294999" pos="-0.00154529 -0.00521101 1.05356e-08" quat="0.587938 0.392849 -0.587936 -0.392847" contype="0" conaffinity="1" group="3" />
                <geom type="mesh" mesh="icub_r_shoulder_2" pos="-0.00154529 -0.00521101 -1.11186e-12" quat="0.499998 0.500002 -0.5 0.5" contype="0" conaffinity="0" group="2" mass="0" />
                <body name="r_shoulder_3" quat="1.05262e-06 0.793352 0.608763 8.07703e-07">
                  <inertial pos="0.01321 6.4e-05 0.08938" mass="0.884" diaginertia="0.00032617 0.000735029 0.000752802" quat="0.758739 -0.00922401 -0.651326 -0.00195885" />
                  <joint name="r_shoulder_yaw" type="hinge" axis="0 0 -1" range="-0.645772 1.74533" armature="0.01" damping="1" />
                  <geom type="box" size="0.0346937 0.0452908 0.0805119" pos="-0.00820158 0.00116522 0.080037" quat="0.00900047 0.793479 0.608524 -0.00309123" contype="0" conaffinity="1" group="3" />
                  <geom type="mesh" mesh="icub_r_arm" pos="-0.0054334 -0.000143922 0" quat="0.560984 0.560986 0.430461 0.430459" contype="0" conaffinity="0" group="2" mass="0" />
                  <body name="r_elbow_1" pos="0.015 0 0.15228" quat="1.76038e-12 1.32679e-06 1 1.32679e-06">
                    <inertial pos="0.0147487 -0.00173622 -0.101432" mass="0.912" diaginertia="0.000382916 0.00495398 0.00516351" quat="0.535051 -0.485241 -0.526621 -0.448255" />
                    <joint name="r_elbow" type="hinge" axis="0 1 0" range="0.0959931 1.85005" armature="0.01" damping="1" />
                    <geom type="box" size="0.0325998 0.0700001 0.0397637" pos="0.0401554 -8.75526e-05 -0.0699999" quat="0.499998 0.5 -0.500002 -0.5" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0345 0.0120001 0.0324999" pos="0.035434 -0.000144049 -0.1718" quat="0.500001 0.499999 0.499999 -0.500001" contype="0" conaffinity="1" group="3" />
                    <geom type="mesh" mesh="icub_r_forearm" pos="0.0354334 -0.000143997 7.5055e-08" quat="0.707104 -0.707109 1.29868e-06 -3.89603e-06" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="icub_r_hand" pos="0.0354339 -0.000143922 -0.1373" quat="0.5 0.499998 -0.5 0.500002" contype="0" conaffinity="0" group="2" mass="0" />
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
    <position name="l_hip_pitch" joint="l_hip_pitch" kp="41.557" kv="0.9235" forcerange="-84 84" ctrlrange="-0.767945 2.30383" />
    <position name="l_hip_roll" joint="l_hip_roll" kp="41.557" kv="0.9235" forcerange="-84 84" ctrlrange="-2.07694 0.296706" />
    <position name="l_hip_yaw" joint="l_hip_yaw" kp="41.557" kv="0.9235" forcerange="-40 40" ctrlrange="-1.37881 1.37881" />
    <position name="l_knee" joint="l_knee" kp="41.557" kv="0.9235" forcerange="-30 30" ctrlrange="-2.18166 0.401426" />
    <position name="l_ankle_pitch" joint="l_ankle_pitch" kp="41.557" kv="0.9235" forcerange="-24 24" ctrlrange="-0.733038 0.366519" />
    <position name="l_ankle_roll" joint="l_ankle_roll" kp="41.557" kv="0.9235" forcerange="-11 11" ctrlrange="-0.418879 0.418879" />
    <position name="r_hip_pitch" joint="r_hip_pitch" kp="41.557" kv="0.9235" forcerange="-84 84" ctrlrange="-0.767945 2.30383" />
    <position name="r_hip_roll" joint="r_hip_roll" kp="41.557" kv="0.9235" forcerange="-84 84" ctrlrange="-2.07694 0.296706" />
    <position name="r_hip_yaw" joint="r_hip_yaw" kp="41.557" kv="0.9235" forcerange="-40 40" ctrlrange="-1.37881 1.37881" />
    <position name="r_knee" joint="r_knee" kp="41.557" kv="0.9235" forcerange="-30 30" ctrlrange="-2.18166 0.401426" />
    <position name="r_ankle_pitch" joint="r_ankle_pitch" kp="41.557" kv="0.9235" forcerange="-24 24" ctrlrange="-0.733038 0.366519" />
    <position name="r_ankle_roll" joint="r_ankle_roll" kp="41.557" kv="0.9235" forcerange="-11 11" ctrlrange="-0.418879 0.418879" />
    <position name="torso_pitch" joint="torso_pitch" kp="41.557" kv="0.9235" forcerange="-36 36" ctrlrange="-0.383972 1.46608" />
    <position name="torso_roll" joint="torso_roll" kp="41.557" kv="0.9235" forcerange="-80 80" ctrlrange="-0.680678 0.680678" />
    <position name="torso_yaw" joint="torso_yaw" kp="41.557" kv="0.9235" forcerange="-80 80" ctrlrange="-1.02974 1.02974" />
    <position name="l_shoulder_pitch" joint="l_shoulder_pitch" kp="41.557" kv="0.9235" forcerange="-84 84" ctrlrange="-1.65806 0.0872665" />
    <position name="l_shoulder_roll" joint="l_shoulder_roll" kp="41.557" kv="0.9235" forcerange="-84 84" ctrlrange="0 2.80649" />
    <position name="l_shoulder_yaw" joint="l_shoulder_yaw" kp="41.557" kv="0.9235" forcerange="-34 34" ctrlrange="-0.645772 1.74533" />
    <position name="l_elbow" joint="l_elbow" kp="41.557" kv="0.9235" forcerange="-20 20" ctrlrange="0.0959931 1.85005" />
    <position name="r_shoulder_pitch" joint="r_shoulder_pitch" kp="41.557" kv="0.9235" forcerange="-84 84" ctrlrange="-1.65806 0.0872665" />
    <position name="r_shoulder_roll" joint="r_shoulder_roll" kp="41.557" kv="0.9235" forcerange="-84 84" ctrlrange="0 2.80649" />
    <position name="r_shoulder_yaw" joint="r_shoulder_yaw" kp="41.557" kv="0.9235" forcerange="-34 34" ctrlrange="-0.645772 1.74533" />
    <position name="r_elbow" joint="r_elbow" kp="41.557" kv="0.9235" forcerange="-20 20" ctrlrange="0.0959931 1.85005" />
  </actuator>
</mujoco>
