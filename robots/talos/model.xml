<mujoco model="talos">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <asset>
    <mesh name="base_link" file="package://talos_data/meshes/torso/base_link.STL" inertia="shell" />
    <mesh name="torso_1" file="package://talos_data/meshes/torso/torso_1.STL" inertia="shell" />
    <mesh name="torso_2" file="package://talos_data/meshes/torso/torso_2.STL" inertia="shell" />
    <mesh name="head_1" file="package://talos_data/meshes/head/head_1.stl" inertia="shell" />
    <mesh name="head_2" file="package://talos_data/meshes/head/head_2.stl" inertia="shell" />
    <mesh name="arm_1_collision" file="package://talos_data/meshes/arm/arm_1_collision.STL" inertia="shell" />
    <mesh name="arm_2_collision" file="package://talos_data/meshes/arm/arm_2_collision.STL" inertia="shell" />
    <mesh name="arm_3_collision" file="package://talos_data/meshes/arm/arm_3_collision.STL" inertia="shell" />
    <mesh name="arm_4_collision" file="package://talos_data/meshes/arm/arm_4_collision.STL" inertia="shell" />
    <mesh name="arm_5_collision" file="package://talos_data/meshes/arm/arm_5_collision.STL" inertia="shell" />
    <mesh name="arm_6_collision" file="package://talos_data/meshes/arm/arm_6_collision.STL" inertia="shell" />
    <mesh name="arm_7" file="package://talos_data/meshes/arm/arm_7.STL" inertia="shell" />
    <mesh name="base_link_2" file="package://talos_data/meshes/gripper/base_link.STL" inertia="shell" />
    <mesh name="gripper_motor_double" file="package://talos_data/meshes/gripper/gripper_motor_double.STL" inertia="shell" />
    <mesh name="inner_double" file="package://talos_data/meshes/gripper/inner_double.STL" inertia="shell" />
    <mesh name="gripper_motor_single" file="package://talos_data/meshes/gripper/gripper_motor_single.STL" inertia="shell" />
    <mesh name="inner_single" file="package://talos_data/meshes/gripper/inner_single.STL" inertia="shell" />
    <mesh name="fingertip" file="package://talos_data/meshes/gripper/fingertip.STL" inertia="shell" />
    <mesh name="arm_1_collision_2" file="package://talos_data/meshes/arm/arm_1_collision.STL" inertia="shell" scale="1 -1 1" />
    <mesh name="arm_2_collision_2" file="package://talos_data/meshes/arm/arm_2_collision.STL" inertia="shell" scale="1 -1 1" />
    <mesh name="arm_3_collision_2" file="package://talos_data/meshes/arm/arm_3_collision.STL" inertia="shell" scale="1 -1 1" />
    <mesh name="arm_4_collision_2" file="package://talos_data/meshes/arm/arm_4_collision.STL" inertia="shell" scale="1 -1 1" />
    <mesh name="arm_5_collision_2" file="package://talos_data/meshes/arm/arm_5_collision.STL" inertia="shell" scale="1 -1 1" />
    <mesh name="arm_6_collision_2" file="package://talos_data/meshes/arm/arm_6_collision.STL" inertia="shell" scale="1 -1 1" />
    <mesh name="arm_7_collision" file="package://talos_data/meshes/arm/arm_7_collision.STL" inertia="shell" scale="1 -1 1" />
    <mesh name="hip_z_lo_res" file="package://talos_data/meshes/v2/hip_z_lo_res.stl" inertia="shell" />
    <mesh name="hip_x_lo_res" file="package://talos_data/meshes/v2/hip_x_lo_res.stl" inertia="shell" />
    <mesh name="hip_y_lo_res" file="package://talos_data/meshes/v2/hip_y_lo_res.stl" inertia="shell" />
    <mesh name="knee_lo_res" file="package://talos_data/meshes/v2/knee_lo_res.stl" inertia="shell" />
    <mesh name="ankle_Y_lo_res" file="package://talos_data/meshes/v2/ankle_Y_lo_res.stl" inertia="shell" />
    <mesh name="ankle_X_lo_res" file="package://talos_data/meshes/v2/ankle_X_lo_res.stl" inertia="shell" />
    <mesh name="hip_z_lo_res_2" file="package://talos_data/meshes/v2/hip_z_lo_res.stl" inertia="shell" scale="1 -1 1" />
    <mesh name="hip_x_lo_res_2" file="package://talos_data/meshes/v2/hip_x_lo_res.stl" inertia="shell" scale="1 -1 1" />
    <mesh name="hip_y_lo_res_2" file="package://talos_data/meshes/v2/hip_y_lo_res.stl" inertia="shell" scale="1 -1 1" />
    <mesh name="knee_lo_res_2" file="package://talos_data/meshes/v2/knee_lo_res.stl" inertia="shell" scale="1 -1 1" />
    <mesh name="ankle_Y_lo_res_2" file="package://talos_data/meshes/v2/ankle_Y_lo_res.stl" inertia="shell" scale="1 -1 1" />
    <mesh name="ankle_X_lo_res_2" file="package://talos_data/meshes/v2/ankle_X_lo_res.stl" inertia="shell" scale="1 -1 1" />
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="base_link" pos="0 0 1.01978">
      <freejoint name="root" />
      <inertial pos="-0.08222 0.00838 -0.07261" mass="13.5381" diaginertia="0.0399402 0.069886 0.0823908" quat="0.0176717 -0.708181 -0.705796 -0.00442393" />
      <geom type="box" size="0.154439 0.22193 0.09837" pos="-0.0437704 0 -0.0865462" contype="0" conaffinity="1" group="3" />
      <geom type="mesh" mesh="base_link" contype="0" conaffinity="0" group="2" mass="0" />
      <body name="torso_1_link" pos="0 0 0.0722">
        <inertial pos="0.00013 -1e-05 -0.01306" mass="3.02433" diaginertia="0.004292 0.00747726 0.00761374" quat="0.393459 0.587402 0.587456 0.393757" />
        <joint name="torso_1_joint" type="hinge" axis="0 0 1" range="-1.309 1.309" armature="0.01" damping="1" frictionloss="1" />
        <geom type="box" size="0.0745131 0.0711266 0.0595229" pos="-0.00541306 -2.63676e-05 -0.00170732" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="torso_1" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="torso_2_link">
          <inertial pos="-0.0412676 -0.000451245 0.190726" mass="19.6435" diaginertia="0.289834 0.385139 0.508643" quat="0.71598 0.000757512 -0.698116 0.00242391" />
          <joint name="torso_2_joint" type="hinge" axis="0 1 0" range="-0.261799 0.785398" armature="0.01" damping="1" frictionloss="1" />
          <geom type="box" size="0.152811 0.227215 0.229089" pos="-0.0608292 -9.34303e-06 0.168296" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.0611173 0.0695692 0.0864706" pos="-0.00333058 6.28941e-05 0.352827" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.111227 0.0936618 0.10101" pos="0.0062251 -2.77385e-05 0.500108" contype="0" conaffinity="1" group="3" />
          <geom type="box" size="0.02 0.0925 0.015" pos="0.056 0.0025 0.5142" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="torso_2" contype="0" conaffinity="0" group="2" mass="0" />
          <geom type="mesh" mesh="head_1" pos="0 0 0.316" contype="0" conaffinity="0" group="2" mass="0" />
          <geom type="mesh" mesh="head_2" pos="0 0 0.316" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="arm_left_1_link" pos="0 0.1575 0.232">
            <inertial pos="-0.01346 0.0913 0.04812" mass="1.42896" diaginertia="0.00153901 0.00568176 0.00582523" quat="0.0546784 -0.765908 -0.639558 0.0368804" />
            <joint name="arm_left_1_joint" type="hinge" axis="0 0 1" range="-1.5708 0.523599" armature="0.01" damping="1" frictionloss="1" />
            <geom type="box" size="0.0591032 0.0612706 0.129432" pos="-0.0189175 0.0737415 0.0587026" quat="0.586449 0.396693 0.499507 -0.499204" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="arm_1_collision" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="arm_left_2_link" pos="0.00493 0.1365 0.04673">
              <inertial pos="0.02607 0.00049 -0.05209" mass="1.67729" diaginertia="0.00273377 0.00793621 0.00814102" quat="0.528427 0.00358292 -0.848971 -0.000263721" />
              <joint name="arm_left_2_joint" type="hinge" axis="1 0 0" range="0 2.87979" armature="0.01" damping="1" frictionloss="1" />
              <geom type="box" size="0.0817593 0.059026 0.109343" pos="0.013272 0.000123374 -0.0508837" contype="0" conaffinity="1" group="3" />
              <geom type="mesh" mesh="arm_2_collision" contype="0" conaffinity="0" group="2" mass="0" />
              <body name="arm_left_3_link">
                <inertial pos="0.00841 0.01428 -0.22291" mass="1.47029" diaginertia="0.00226525 0.00418428 0.00476548" quat="0.230343 -0.741884 -0.340662 -0.529622" />
                <joint name="arm_left_3_joint" type="hinge" axis="0 0 1" range="-2.44346 2.44346" armature="0.01" damping="1" frictionloss="1" />
                <geom type="box" size="0.068983 0.0718617 0.0879809" pos="0.00999888 0.0131436 -0.250208" contype="0" conaffinity="1" group="3" />
                <geom type="mesh" mesh="arm_3_collision" contype="0" conaffinity="0" group="2" mass="0" />
                <body name="arm_left_4_link" pos="0.02 0 -0.273">
                  <inertial pos="-0.00655 -0.02107 -0.02612" mass="1.10216" diaginertia="0.000955186 0.00218209 0.00261273" quat="0.493309 -0.397358 -0.703654 -0.321906" />
                  <joint name="arm_left_4_joint" type="hinge" axis="0 1 0" range="-2.35619 0" armature="0.01" damping="1" frictionloss="1" />
                  <geom type="box" size="0.0624547 0.0586134 0.0790977" pos="-0.00341474 -0.0127967 -0.0201391" contype="0" conaffinity="1" group="3" />
                  <geom type="mesh" mesh="arm_4_collision" contype="0" conaffinity="0" group="2" mass="0" />
                  <body name="arm_left_5_link" pos="-0.02 0 -0.2643">
                    <inertial pos="-0.00297734 0.00355979 -0.00955012" mass="3.77974" diaginertia="0.00604992 0.0406483 0.0410575" quat="0.525998 -0.493301 -0.495456 -0.484255" />
                    <joint name="arm_left_5_joint" type="hinge" axis="0 0 1" range="-2.53073 2.53073" armature="0.01" damping="1" frictionloss="1" />
                    <geom type="box" size="0.076 0.0631708 0.0992656" pos="0 0.00567431 0.0740146" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0285137 0.0295 0.026421" pos="5.12227e-08 0 -0.00150075" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0450554 0.0475572 0.0501287" pos="-0.00305727 0 -0.0304708" quat="0.99875 0 0.0499792 0" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0225 0.0225 0.00785" pos="-0.0050915 0 -0.0507452" quat="0.706223 0.0353406 0.0353406 0.706223" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.025 0.025 0.004875" pos="-0.00636188 0 -0.0634066" quat="0.99875 0 0.0499792 0" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0535271 0.0519414 0.0340766" pos="-0.0148208 -0.00388755 -0.112451" quat="0.99875 0 0.0499792 0" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0226685 0.0514267 0.0531073" pos="-0.016077 0.0428815 -0.141532" quat="0.258758 0.629581 -0.24234 -0.691334" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0170519 0.0443886 0.0475152" pos="-0.0173465 0.0388482 -0.172889" quat="0.309504 0.65827 0.342003 0.594913" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0222877 0.0524128 0.0529063" pos="-0.0165178 -0.0427975 -0.140722" quat="0.239237 -0.694487 0.264529 -0.624883" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0156014 0.0172599 0.0442403" pos="-0.0172617 -0.0388015 -0.172523" quat="0.30856 0.949832 0.0171878 -0.0481011" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0101486 0.0155002 0.0318342" pos="0.0105326 0.0560284 -0.215559" quat="0.0290094 0.70009 0.706507 -0.0993951" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0101486 0.0155002 0.0318342" pos="-0.0531477 0.0560284 -0.20917" quat="0.0290094 0.70009 0.706507 -0.0993951" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0101486 0.0155002 0.0318342" pos="-0.0213076 -0.0560284 -0.212365" quat="0.0290061 -0.700082 0.706516 0.0993975" contype="0" conaffinity="1" group="3" />
                    <geom type="mesh" mesh="arm_5_collision" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="arm_6_collision" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="arm_7" quat="0.99875 0 0.0499792 0" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="base_link_2" pos="-0.0092321 0 -0.092013" quat="0.99875 0 0.0499792 0" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="gripper_motor_double" pos="-0.0122271 0.02025 -0.121863" quat="0.99875 0 0.0499792 0" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="inner_double" pos="-0.0148208 0.00525 -0.147713" quat="0.99875 0 0.0499792 0" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="gripper_motor_single" pos="-0.0122271 -0.02025 -0.121863" quat="0.99875 0 0.0499792 0" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="inner_single" pos="-0.0148208 -0.00525 -0.147713" quat="0.99875 0 0.0499792 0" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="fingertip" pos="0.0104773 0.05114 -0.216111" quat="0.99875 0 0.0499792 0" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="fingertip" pos="-0.053203 0.05114 -0.209721" quat="0.99875 0 0.0499792 0" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="fingertip" pos="-0.0213629 -0.05114 -0.212916" quat="0 -0.0499792 0 -0.99875" contype="0" conaffinity="0" group="2" mass="0" />
                  </body>
                </body>
              </body>
            </body>
          </body>
          <body name="arm_right_1_link" pos="0 -0.1575 0.232">
            <inertial pos="-0.01346 -0.0913 0.04812" mass="1.42896" diaginertia="0.00153901 0.00568176 0.00582523" quat="0.0546784 -0.765908 -0.639558 0.0368804" />
            <joint name="arm_right_1_joint" type="hinge" axis="0 0 1" range="-0.523599 1.5708" armature="0.01" damping="1" frictionloss="1" />
            <geom type="box" size="0.0591032 0.0612706 0.129432" pos="-0.0189175 -0.0737415 0.0587026" quat="0.586449 -0.396693 0.499507 0.499204" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="arm_1_collision_2" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="arm_right_2_link" pos="0.00493 -0.1365 0.04673">
              <inertial pos="0.02607 0.00049 -0.05209" mass="1.67729" diaginertia="0.00273377 0.00793621 0.00814102" quat="0.528427 0.00358292 -0.848971 -0.000263721" />
              <joint name="arm_right_2_joint" type="hinge" axis="1 0 0" range="-2.87979 0" armature="0.01" damping="1" frictionloss="1" />
              <geom type="box" size="0.0817593 0.059026 0.109343" pos="0.013272 -0.000123374 -0.0508837" contype="0" conaffinity="1" group="3" />
              <geom type="mesh" mesh="arm_2_collision_2" contype="0" conaffinity="0" group="2" mass="0" />
              <body name="arm_right_3_link">
                <inertial pos="0.00841 0.01428 -0.22291" mass="1.47029" diaginertia="0.00226525 0.00418428 0.00476548" quat="0.230343 -0.741884 -0.340662 -0.529622" />
                <joint name="arm_right_3_joint" type="hinge" axis="0 0 1" range="-2.44346 2.44346" armature="0.01" damping="1" frictionloss="1" />
                <geom type="box" size="0.068983 0.0718617 0.0879809" pos="0.00999888 -0.0131436 -0.250208" contype="0" conaffinity="1" group="3" />
                <geom type="mesh" mesh="arm_3_collision_2" contype="0" conaffinity="0" group="2" mass="0" />
                <body name="arm_right_4_link" pos="0.02 0 -0.273">
                  <inertial pos="-0.00655 -0.02107 -0.02612" mass="1.10216" diaginertia="0.000955186 0.00218209 0.00261273" quat="0.493309 -0.397358 -0.703654 -0.321906" />
                  <joint name="arm_right_4_joint" type="hinge" axis="0 1 0" range="-2.35619 0" armature="0.01" damping="1" frictionloss="1" />
                  <geom type="box" size="0.0624547 0.0586134 0.0790977" pos="-0.00341474 0.0127967 -0.0201391" contype="0" conaffinity="1" group="3" />
                  <geom type="mesh" mesh="arm_4_collision_2" contype="0" conaffinity="0" group="2" mass="0" />
                  <body name="arm_right_5_link" pos="-0.02 0 -0.2643">
                    <inertial pos="-0.00524182 -0.000590427 -0.00932291" mass="3.77974" diaginertia="0.00609968 0.0405807 0.0410602" quat="0.539741 -0.497823 -0.518532 -0.438151" />
                    <joint name="arm_right_5_joint" type="hinge" axis="0 0 1" range="-2.53073 2.53073" armature="0.01" damping="1" frictionloss="1" />
                    <geom type="box" size="0.076 0.0631708 0.0992656" pos="0 -0.00567431 0.0740146" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0285137 0.0295 0.026421" pos="5.12227e-08 0 -0.00150075" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0450554 0.0475572 0.0501287" pos="-0.00305727 0 -0.0304708" quat="0.99875 0 0.0499792 0" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0225 0.0225 0.00785" pos="-0.0050915 0 -0.0507452" quat="0.706223 -0.0353406 0.0353406 -0.706223" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.025 0.025 0.004875" pos="-0.00636188 0 -0.0634066" quat="4.89047e-12 -0.0499792 0 -0.99875" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0535271 0.0519414 0.0340766" pos="-0.00781521 0.00388755 -0.113154" quat="4.89047e-12 -0.0499792 0 -0.99875" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0226685 0.0514267 0.0531073" pos="-0.0123615 -0.0428815 -0.141904" quat="0.625027 0.266962 0.695454 0.233272" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0170519 0.0443886 0.0475152" pos="-0.0173469 -0.0388482 -0.172888" quat="0.657659 0.309396 -0.595589 -0.342101" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0222877 0.0524128 0.0529063" pos="-0.0117687 0.0427975 -0.141199" quat="0.691094 -0.239323 -0.628633 0.26445" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0156014 0.0172599 0.0442403" pos="-0.0173573 0.0388015 -0.172513" quat="0.0469643 -0.0137026 -0.949889 -0.308734" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0101486 0.0155002 0.0318342" pos="-0.0531477 -0.0560284 -0.20917" quat="0.0290061 -0.700082 0.706516 0.0993975" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0101486 0.0155002 0.0318342" pos="0.0105326 -0.0560284 -0.215559" quat="0.0290061 -0.700082 0.706516 0.0993975" contype="0" conaffinity="1" group="3" />
                    <geom type="box" size="0.0101486 0.0155002 0.0318342" pos="-0.0213075 0.0560284 -0.212365" quat="0.0290094 0.70009 0.706507 -0.0993951" contype="0" conaffinity="1" group="3" />
                    <geom type="mesh" mesh="arm_5_collision_2" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="arm_6_collision_2" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="arm_7_collision" quat="0.99875 0 0.0499792 0" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="base_link_2" pos="-0.0092321 0 -0.092013" quat="4.89047e-12 -0.0499792 0 -0.99875" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="gripper_motor_double" pos="-0.0122271 -0.02025 -0.121863" quat="4.89047e-12 -0.0499792 0 -0.99875" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="inner_double" pos="-0.0148208 -0.00525 -0.147713" quat="4.89047e-12 -0.0499792 0 -0.99875" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="gripper_motor_single" pos="-0.0122271 0.02025 -0.121863" quat="4.89047e-12 -0.0499792 0 -0.99875" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="inner_single" pos="-0.0148208 0.00525 -0.147713" quat="4.89047e-12 -0.0499792 0 -0.99875" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="fingertip" pos="-0.053203 -0.05114 -0.209721" quat="4.89047e-12 -0.0499792 0 -0.99875" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="fingertip" pos="0.0104773 -0.05114 -0.216111" quat="4.89047e-12 -0.0499792 0 -0.99875" contype="0" conaffinity="0" group="2" mass="0" />
                    <geom type="mesh" mesh="fingertip" pos="-0.0213629 0.05114 -0.212916" quat="0.99875 0 0.0499792 4.99375e-12" contype="0" conaffinity="0" group="2" mass="0" />
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="leg_left_1_link" pos="-0.02 0.085 -0.27105">
        <inertial pos="0.0232 -9e-05 0.04949" mass="1.88569" diaginertia="0.00264966 0.00441811 0.00599623" quat="0.633624 -0.618402 -0.32282 -0.334495" />
        <joint name="leg_left_1_joint" type="hinge" axis="0 0 1" range="-0.349066 1.5708" armature="0.01" />
        <geom type="box" size="0.0955 0.0525191 0.103402" pos="0.0125 0.00187305 0.0523488" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip_z_lo_res" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="leg_left_2_link">
          <inertial pos="0.01583 -0.00021 0.00619" mass="2.37607" diaginertia="0.00333816 0.00404402 0.00422683" quat="0.987193 -0.0128873 -0.135306 0.0835294" />
          <joint name="leg_left_2_joint" type="hinge" axis="1 0 0" range="-0.5236 0.5236" armature="0.01" />
          <geom type="box" size="0.0617409 0.0872604 0.0456632" pos="-0.0203853 0.0191559 -0.000336077" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="hip_x_lo_res" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="leg_left_3_link">
            <inertial pos="0.00658 0.06563 -0.17278" mass="6.82734" diaginertia="0.0244428 0.111725 0.123997" quat="0.712444 0.0465733 -0.694168 -0.0915695" />
            <joint name="leg_left_3_joint" type="hinge" axis="0 1 0" range="-2.095 0.7" armature="0.01" />
            <geom type="box" size="0.0684315 0.138781 0.250333" pos="0.00468352 0.0597067 -0.193153" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="hip_y_lo_res" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="leg_left_4_link" pos="0 0 -0.38">
              <inertial pos="0.0152 0.02331 -0.12063" mass="3.63668" diaginertia="0.0116426 0.029432 0.0353164" quat="0.70915 -0.0236311 -0.70409 0.0283908" />
              <joint name="leg_left_4_joint" type="hinge" axis="0 1 0" range="0 2.618" armature="0.01" />
              <geom type="box" size="0.0671172 0.117997 0.209069" pos="0.00734179 0.0468033 -0.149053" contype="0" conaffinity="1" group="3" />
              <geom type="mesh" mesh="knee_lo_res" contype="0" conaffinity="0" group="2" mass="0" />
              <body name="leg_left_5_link" pos="0 0 -0.325">
                <inertial pos="-0.01106 0.04708 0.05271" mass="1.24433" diaginertia="0.00286034 0.0100789 0.0119817" quat="0.714624 -0.0564083 -0.627116 -0.304721" />
                <joint name="leg_left_5_joint" type="hinge" axis="0 1 0" range="-1.309 0.768" armature="0.01" />
                <geom type="box" size="0.0571388 0.0879028 0.039813" pos="-0.0271901 0.0262178 -1.11759e-08" contype="0" conaffinity="1" group="3" />
                <geom type="mesh" mesh="ankle_Y_lo_res" contype="0" conaffinity="0" group="2" mass="0" />
                <body name="leg_left_6_link">
                  <inertial pos="-0.0207399 -0.000188816 -0.0608792" mass="1.60457" diaginertia="0.00336343 0.00574376 0.00669828" quat="0.690886 0.674983 -0.185833 0.180392" />
                  <joint name="leg_left_6_joint" type="hinge" axis="1 0 0" range="-0.5236 0.5236" armature="0.01" />
                  <geom name="left_sole_link" type="box" size="0.110415 0.0672063 0.01" pos="-0.00586522 -1.04955e-05 -0.0975125" quat="1 0.000854 0 0" contype="0" conaffinity="1" condim="3" friction="0.8 0.005 0.0001" group="3" />
                  <geom type="mesh" mesh="ankle_X_lo_res" contype="0" conaffinity="0" group="2" mass="0" />
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="leg_right_1_link" pos="-0.02 -0.085 -0.27105">
        <inertial pos="0.0232 -9e-05 0.04949" mass="1.88569" diaginertia="0.00264966 0.00441811 0.00599623" quat="0.633624 -0.618402 -0.32282 -0.334495" />
        <joint name="leg_right_1_joint" type="hinge" axis="0 0 1" range="-1.5708 0.349066" armature="0.01" />
        <geom type="box" size="0.0955 0.0525191 0.103402" pos="0.0125 -0.00187305 0.0523488" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="hip_z_lo_res_2" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="leg_right_2_link">
          <inertial pos="0.01583 -0.00021 0.00619" mass="2.37607" diaginertia="0.00333816 0.00404402 0.00422683" quat="0.987193 -0.0128873 -0.135306 0.0835294" />
          <joint name="leg_right_2_joint" type="hinge" axis="1 0 0" range="-0.5236 0.5236" armature="0.01" />
          <geom type="box" size="0.0617409 0.0872604 0.0456632" pos="-0.0203853 -0.0191559 -0.000336077" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="hip_x_lo_res_2" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="leg_right_3_link">
            <inertial pos="0.00658 -0.06563 -0.17278" mass="6.82734" diaginertia="0.0244428 0.111725 0.123997" quat="0.712444 -0.0465733 -0.694168 0.0915695" />
            <joint name="leg_right_3_joint" type="hinge" axis="0 1 0" range="-2.095 0.7" armature="0.01" />
            <geom type="box" size="0.0684315 0.138781 0.250333" pos="0.00468352 -0.0597067 -0.193153" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="hip_y_lo_res_2" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="leg_right_4_link" pos="0 0 -0.38">
              <inertial pos="0.0152 -0.02331 -0.12063" mass="3.63668" diaginertia="0.0116426 0.029432 0.0353164" quat="0.70915 0.0236311 -0.70409 -0.0283908" />
              <joint name="leg_right_4_joint" type="hinge" axis="0 1 0" range="0 2.618" armature="0.01" />
              <geom type="box" size="0.0671172 0.117997 0.209069" pos="0.00734179 -0.0468033 -0.149053" contype="0" conaffinity="1" group="3" />
              <geom type="mesh" mesh="knee_lo_res_2" contype="0" conaffinity="0" group="2" mass="0" />
              <body name="leg_right_5_link" pos="0 0 -0.325">
                <inertial pos="-0.01106 -0.04708 0.05271" mass="1.24433" diaginertia="0.00286034 0.0100789 0.0119817" quat="0.714624 0.0564083 -0.627116 0.304721" />
                <joint name="leg_right_5_joint" type="hinge" axis="0 1 0" range="-1.309 0.768" armature="0.01" />
                <geom type="box" size="0.0571388 0.0879028 0.039813" pos="-0.0271901 -0.0262178 -1.11759e-08" contype="0" conaffinity="1" group="3" />
                <geom type="mesh" mesh="ankle_Y_lo_res_2" contype="0" conaffinity="0" group="2" mass="0" />
                <body name="leg_right_6_link">
                  <inertial pos="-0.0207399 -0.000188816 -0.0608792" mass="1.60457" diaginertia="0.00336343 0.00574376 0.00669828" quat="0.690886 0.674983 -0.185833 0.180392" />
                  <joint name="leg_right_6_joint" type="hinge" axis="1 0 0" range="-0.5236 0.5236" armature="0.01" />
                  <geom name="right_sole_link" type="box" size="0.110415 0.0672063 0.01" pos="-0.00586522 -1.0637e-05 -0.0975125" quat="1 0.000854 0 0" contype="0" conaffinity="1" condim="3" friction="0.8 0.005 0.0001" group="3" />
                  <geom type="mesh" mesh="ankle_X_lo_res_2" contype="0" conaffinity="0" group="2" mass="0" />
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="torso_1_joint" joint="torso_1_joint" kp="80" kv="2" forcerange="-78 78" ctrlrange="-1.309 1.309" />
    <position name="torso_2_joint" joint="torso_2_joint" kp="80" kv="2" forcerange="-78 78" ctrlrange="-0.261799 0.785398" />
    <position name="arm_left_1_joint" joint="arm_left_1_joint" kp="80" kv="2" forcerange="-44.64 44.64" ctrlrange="-1.5708 0.523599" />
    <position name="arm_left_2_joint" joint="arm_left_2_joint" kp="80" kv="2" forcerange="-22.32 22.32" ctrlrange="0 2.87979" />
    <position name="arm_left_3_joint" joint="arm_left_3_joint" kp="80" kv="2" forcerange="-17.86 17.86" ctrlrange="-2.44346 2.44346" />
    <position name="arm_left_4_joint" joint="arm_left_4_joint" kp="80" kv="2" forcerange="-17.86 17.86" ctrlrange="-2.35619 0" />
    <position name="arm_left_5_joint" joint="arm_left_5_joint" kp="80" kv="2" forcerange="-3 3" ctrlrange="-2.53073 2.53073" />
    <position name="arm_right_1_joint" joint="arm_right_1_joint" kp="80" kv="2" forcerange="-44.64 44.64" ctrlrange="-0.523599 1.5708" />
    <position name="arm_right_2_joint" joint="arm_right_2_joint" kp="80" kv="2" forcerange="-22.32 22.32" ctrlrange="-2.87979 0" />
    <position name="arm_right_3_joint" joint="arm_right_3_joint" kp="80" kv="2" forcerange="-17.86 17.86" ctrlrange="-2.44346 2.44346" />
    <position name="arm_right_4_joint" joint="arm_right_4_joint" kp="80" kv="2" forcerange="-17.86 17.86" ctrlrange="-2.35619 0" />
    <position name="arm_right_5_joint" joint="arm_right_5_joint" kp="80" kv="2" forcerange="-3 3" ctrlrange="-2.53073 2.53073" />
    <position name="leg_left_1_joint" joint="leg_left_1_joint" kp="80" kv="2" forcerange="-100 100" ctrlrange="-0.349066 1.5708" />
    <position name="leg_left_2_joint" joint="leg_left_2_joint" kp="80" kv="2" forcerange="-160 160" ctrlrange="-0.5236 0.5236" />
    <position name="leg_left_3_joint" joint="leg_left_3_joint" kp="80" kv="2" forcerange="-160 160" ctrlrange="-2.095 0.7" />
    <position name="leg_left_4_joint" joint="leg_left_4_joint" kp="80" kv="2" forcerange="-300 300" ctrlrange="0 2.618" />
    <position name="leg_left_5_joint" joint="leg_left_5_joint" kp="80" kv="2" forcerange="-160 160" ctrlrange="-1.309 0.768" />
    <position name="leg_left_6_joint" joint="leg_left_6_joint" kp="80" kv="2" forcerange="-100 100" ctrlrange="-0.5236 0.5236" />
    <position name="leg_right_1_joint" joint="leg_right_1_joint" kp="80" kv="2" forcerange="-100 100" ctrlrange="-1.5708 0.349066" />
    <position name="leg_right_2_joint" joint="leg_right_2_joint" kp="80" kv="2" forcerange="-160 160" ctrlrange="-0.5236 0.5236" />
    <position name="leg_right_3_joint" joint="leg_right_3_joint" kp="80" kv="2" forcerange="-160 160" ctrlrange="-2.095 0.7" />
    <position name="leg_right_4_joint" joint="leg_right_4_joint" kp="80" kv="2" forcerange="-300 300" ctrlrange="0 2.618" />
    <position name="leg_right_5_joint" joint="leg_right_5_joint" kp="80" kv="2" forcerange="-160 160" ctrlrange="-1.309 0.768" />
    <position name="leg_right_6_joint" joint="leg_right_6_joint" kp="80" kv="2" forcerange="-100 100" ctrlrange="-0.5236 0.5236" />
  </actuator>
</mujoco>
