<mujoco model="romeo">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <asset>
    <mesh name="TrunkYaw" file="package://romeo_description/meshes/V1/visual/TrunkYaw.dae" inertia="shell" />
    <mesh name="LHipPitch" file="package://romeo_description/meshes/V1/visual/LHipPitch.dae" inertia="shell" />
    <mesh name="LKneePitch" file="package://romeo_description/meshes/V1/visual/LKneePitch.dae" inertia="shell" />
    <mesh name="LAnkleRoll" file="package://romeo_description/meshes/V1/visual/LAnkleRoll.dae" inertia="shell" />
    <mesh name="RHipPitch" file="package://romeo_description/meshes/V1/visual/RHipPitch.dae" inertia="shell" />
    <mesh name="RKneePitch" file="package://romeo_description/meshes/V1/visual/RKneePitch.dae" inertia="shell" />
    <mesh name="RAnkleRoll" file="package://romeo_description/meshes/V1/visual/RAnkleRoll.dae" inertia="shell" />
    <mesh name="Torso" file="package://romeo_description/meshes/V1/visual/Torso.dae" inertia="shell" />
    <mesh name="NeckPitch" file="package://romeo_description/meshes/V1/visual/NeckPitch.dae" inertia="shell" />
    <mesh name="HeadRoll" file="package://romeo_description/meshes/V1/visual/HeadRoll.dae" inertia="shell" />
    <mesh name="LShoulderYaw" file="package://romeo_description/meshes/V1/visual/LShoulderYaw.dae" inertia="shell" />
    <mesh name="LElbowYaw" file="package://romeo_description/meshes/V1/visual/LElbowYaw.dae" inertia="shell" />
    <mesh name="LWristRoll" file="package://romeo_description/meshes/V1/visual/LWristRoll.dae" inertia="shell" />
    <mesh name="LWristYaw" file="package://romeo_description/meshes/V1/visual/LWristYaw.dae" inertia="shell" />
    <mesh name="LWristPitch" file="package://romeo_description/meshes/V1/visual/LWristPitch.dae" inertia="shell" />
    <mesh name="Phalax" file="package://romeo_description/meshes/V1/visual/Phalax.dae" inertia="shell" />
    <mesh name="LThumb" file="package://romeo_description/meshes/V1/visual/LThumb.dae" inertia="shell" />
    <mesh name="PhalaxEnd" file="package://romeo_description/meshes/V1/visual/PhalaxEnd.dae" inertia="shell" />
    <mesh name="RShoulderYaw" file="package://romeo_description/meshes/V1/visual/RShoulderYaw.dae" inertia="shell" />
    <mesh name="RElbowYaw" file="package://romeo_description/meshes/V1/visual/RElbowYaw.dae" inertia="shell" />
    <mesh name="RWristRoll" file="package://romeo_description/meshes/V1/visual/RWristRoll.dae" inertia="shell" />
    <mesh name="RWristYaw" file="package://romeo_description/meshes/V1/visual/RWristYaw.dae" inertia="shell" />
    <mesh name="RWristPitch" file="package://romeo_description/meshes/V1/visual/RWristPitch.dae" inertia="shell" />
    <mesh name="RThumb" file="package://romeo_description/meshes/V1/visual/RThumb.dae" inertia="shell" />
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="body" pos="0 0 0.840732">
      <freejoint name="root" />
      <inertial pos="0.00932 0 -0.2119" mass="4.16277" diaginertia="0.0214372 0.238167 0.241916" quat="0.702533 -0.00558349 -0.711598 -0.00666404" />
      <geom type="box" size="0.104925 0.136034 0.0907956" pos="0.000275798 -0.0014343 -0.141635" contype="0" conaffinity="1" group="3" />
      <geom type="mesh" mesh="TrunkYaw" contype="0" conaffinity="0" group="2" mass="0" />
      <body name="LHipYawLink" pos="0 0.096 -0.20004">
        <inertial pos="-0.00871 -0.00022 0.06319" mass="0.49477" diaginertia="0.000622773 0.00303668 0.00347998" quat="0.5 -0.5 -0.5 -0.5" />
        <joint name="LHipYaw" type="hinge" axis="0 0 1" range="-0.261799 0.261799" armature="0.01" />
        <body name="LHipRollLink">
          <inertial pos="0.00293 -0.00027 0.00011" mass="0.6607" diaginertia="0.000509559 0.00089862 0.000935392" quat="0 0.707107 0.707107 0" />
          <joint name="LHipRoll" type="hinge" axis="1 0 0" range="-0.261799 0.523599" armature="0.01" />
          <body name="LHipPitchLink">
            <inertial pos="-0.00971 0.00135 -0.15083" mass="4.33935" diaginertia="0.0121687 0.132895 0.133977" quat="0.5 -0.5 -0.5 -0.5" />
            <joint name="LHipPitch" type="hinge" axis="0 1 0" range="-1.71042 0.401426" armature="0.01" />
            <geom type="box" size="0.0923227 0.0728358 0.200521" pos="-0.0139158 0.00101545 -0.149026" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="LHipPitch" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="LKneePitchLink" pos="0 0 -0.32">
              <inertial pos="-0.00532 -0.00075 -0.12258" mass="2.61063" diaginertia="0.00398482 0.054913 0.0549663" quat="0.5 -0.5 -0.5 -0.5" />
              <joint name="LKneePitch" type="hinge" axis="0 1 0" range="0 2.00713" armature="0.01" />
              <geom type="box" size="0.0682356 0.0546095 0.180055" pos="-0.00532755 -0.000149751 -0.144743" contype="0" conaffinity="1" group="3" />
              <geom type="mesh" mesh="LKneePitch" contype="0" conaffinity="0" group="2" mass="0" />
              <body name="LAnklePitchLink" pos="0 0 -0.29">
                <inertial pos="0.00059 0.00051 0.00038" mass="0.5008" diaginertia="0.000281451 0.000429952 0.000527665" quat="0 0.707107 0.707107 0" />
                <joint name="LAnklePitch" type="hinge" axis="0 1 0" range="-0.523599 0.785398" armature="0.01" />
                <body name="l_ankle">
                  <inertial pos="0.07856 -0.00603 -0.04513" mass="1.07155" diaginertia="0.00350696 0.0147353 0.0162129" quat="0.707107 0.707107 0 0" />
                  <joint name="LAnkleRoll" type="hinge" axis="1 0 0" range="-0.349066 0.349066" armature="0.01" />
                  <geom name="l_sole" type="box" size="0.122162 0.0632583 0.01" pos="0.0332376 0.00731315 -0.0574798" quat="1 0 -5e-08 0" contype="0" conaffinity="1" condim="3" friction="0.8 0.005 0.0001" group="3" />
                  <geom type="mesh" mesh="LAnkleRoll" contype="0" conaffinity="0" group="2" mass="0" />
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="RHipYawLink" pos="0 -0.096 -0.20004">
        <inertial pos="-0.00871 0.00022 0.06319" mass="0.49477" diaginertia="0.000622773 0.00303668 0.00347998" quat="0.5 -0.5 -0.5 -0.5" />
        <joint name="RHipYaw" type="hinge" axis="0 0 1" range="-0.261799 0.261799" armature="0.01" />
        <body name="RHipRollLink">
          <inertial pos="0.00293 0.00027 0.00011" mass="0.6607" diaginertia="0.000509559 0.00089862 0.000935392" quat="0 0.707107 0.707107 0" />
          <joint name="RHipRoll" type="hinge" axis="1 0 0" range="-0.523599 0.261799" armature="0.01" />
          <body name="RHipPitchLink">
            <inertial pos="-0.00971 -0.00135 -0.15083" mass="4.33935" diaginertia="0.0121687 0.132895 0.133977" quat="0.5 -0.5 -0.5 -0.5" />
            <joint name="RHipPitch" type="hinge" axis="0 1 0" range="-1.71042 0.401426" armature="0.01" />
            <geom type="box" size="0.0923227 0.0728358 0.200521" pos="-0.0139158 -0.00101545 -0.149026" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="RHipPitch" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="RKneePitchLink" pos="0 0 -0.32">
              <inertial pos="-0.00532 0.00075 -0.12258" mass="2.61063" diaginertia="0.00398482 0.054913 0.0549663" quat="0.5 -0.5 -0.5 -0.5" />
              <joint name="RKneePitch" type="hinge" axis="0 1 0" range="0 2.00713" armature="0.01" />
              <geom type="box" size="0.0682356 0.0546095 0.180055" pos="-0.00532755 0.000149651 -0.144743" contype="0" conaffinity="1" group="3" />
              <geom type="mesh" mesh="RKneePitch" contype="0" conaffinity="0" group="2" mass="0" />
              <body name="RAnklePitchLink" pos="0 0 -0.29">
                <inertial pos="0.00059 -0.00051 0.00038" mass="0.5008" diaginertia="0.000281451 0.000429952 0.000527665" quat="0 0.707107 0.707107 0" />
                <joint name="RAnklePitch" type="hinge" axis="0 1 0" range="-0.523599 0.785398" armature="0.01" />
                <body name="r_ankle">
                  <inertial pos="0.07856 0.00603 -0.04513" mass="1.07155" diaginertia="0.00350696 0.0147353 0.0162129" quat="0.707107 0.707107 0 0" />
                  <joint name="RAnkleRoll" type="hinge" axis="1 0 0" range="-0.349066 0.349066" armature="0.01" />
                  <geom name="r_sole" type="box" size="0.122162 0.0632583 0.01" pos="0.0332376 -0.00731315 -0.0574798" quat="1 0 -5e-08 0" contype="0" conaffinity="1" condim="3" friction="0.8 0.005 0.0001" group="3" />
                  <geom type="mesh" mesh="RAnkleRoll" contype="0" conaffinity="0" group="2" mass="0" />
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="torso" pos="0 0 0.2">
        <inertial pos="0.00365942 0 -0.0112121" mass="12.2231" diaginertia="0.118665 0.226368 0.227169" quat="0.634408 -0.322009 -0.632966 -0.305272" />
        <joint name="TrunkYaw" type="hinge" axis="0 0 1" range="-0.785398 0.785398" armature="0.01" />
        <geom type="box" size="0.134535 0.169196 0.178291" pos="0.000963602 -5.72205e-08 -0.0848274" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.047229 0.0460449 0.0759" pos="0 7.40004e-05 0.122039" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.105792 0.0928707 0.115837" pos="0.0284059 -4.76837e-08 0.205908" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="Torso" contype="0" conaffinity="0" group="2" mass="0" />
        <geom type="mesh" mesh="NeckPitch" pos="0 0 0.0835" contype="0" conaffinity="0" group="2" mass="0" />
        <geom type="mesh" mesh="HeadRoll" pos="0 0 0.17861" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="LShoulderPitchLink" pos="0.005 0.19 0" quat="0.973211 -0.0851385 -0.0186124 -0.212758">
          <inertial pos="0.00149 -0.03299 0.00018" mass="0.69402" diaginertia="0.000570572 0.00194066 0.00201011" quat="0.493305 0.505787 0.509604 0.491053" />
          <joint name="LShoulderPitch" type="hinge" axis="0 1 0" range="-1.44478 2.22041" armature="0.01" />
          <body name="LShoulderYawLink" quat="0.976928 0 0 0.213571">
            <inertial pos="0.09367 0.01373 0.00103" mass="0.57151" diaginertia="0.000676406 0.00656723 0.00664554" quat="0.998112 0.0307702 -0.0045578 0.0529676" />
            <joint name="LShoulderYaw" type="hinge" axis="0 0 1" range="-0.430472 1.14032" armature="0.01" />
            <geom type="box" size="0.117678 0.0505297 0.0549506" pos="0.0715285 0.0043797 5.00679e-08" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="LShoulderYaw" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="LElbowRollLink" pos="0.205 0 0" quat="0.996195 0.0871493 0 0">
              <inertial pos="-0.02231 -0.0024 0" mass="0.39848" diaginertia="0.000178995 0.00077956 0.00080433" quat="0.705963 0.708247 0.00128557 0.00126491" />
              <joint name="LElbowRoll" type="hinge" axis="1 0 0" range="-2.0944 2.0944" armature="0.01" />
              <body name="LElbowYawLink">
                <inertial pos="0.132726 0.000651346 0.00429803" mass="0.72992" diaginertia="0.000747276 0.00769731 0.00791335" quat="0.959319 -0.275301 -0.0372156 -0.0503067" />
                <joint name="LElbowYaw" type="hinge" axis="0 0 1" range="-1.5708 0" armature="0.01" />
                <geom type="box" size="0.101694 0.0427822 0.0453192" pos="0.0609959 0.00208425 -5.00679e-08" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0186938 0.030885 0.0313615" pos="0.178918 -5.65598e-05 -0.000342294" quat="0.980067 -0.198669 0 0" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.021063 0.021063 0.021063" pos="0.1823 0 0" quat="0.969061 -0.196438 -0.0296888 -0.146459" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0647621 0.0393968 0.0225349" pos="0.230575 -0.00975887 0.0145446" quat="0.961256 -0.210079 -0.126285 -0.126117" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0127254 0.00928725 0.00709605" pos="0.293947 -0.00135065 0.0188272" quat="0.890801 -0.15321 0.393314 -0.168237" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0127254 0.00928725 0.00709605" pos="0.29213 -0.0242891 0.0297953" quat="0.892341 -0.117001 0.379063 -0.215289" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0127254 0.00928725 0.00709605" pos="0.269887 -0.0431895 0.0343573" quat="0.890552 -0.080356 0.363398 -0.261537" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0149763 0.0098945 0.0102179" pos="0.24375 -0.0425316 0.0147329" quat="0.281827 0.651448 -0.0765474 -0.700235" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0127254 0.00928725 0.00709605" pos="0.297132 -0.00681952 0.00813922" quat="0.567919 -0.0466233 0.791007 -0.222717" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0127254 0.00928725 0.00709605" pos="0.29529 -0.0298517 0.0191484" quat="0.576478 0.00845562 0.779509 -0.244881" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0127254 0.00928725 0.00709605" pos="0.273009 -0.0488434 0.0237475" quat="0.582888 0.0635031 0.765103 -0.266132" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0127254 0.00928725 0.00709605" pos="0.252244 -0.047809 0.00151187" quat="0.281682 0.916703 0.0770827 -0.272709" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0118107 0.0086202 0.0068673" pos="0.289218 -0.00892577 -1.88892e-05" quat="0.0878697 0.0728655 0.969795 -0.215563" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0118107 0.0086202 0.0068673" pos="0.287652 -0.0309264 0.0105388" quat="0.10108 0.131572 0.964233 -0.206705" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0118107 0.0086202 0.0068673" pos="0.265779 -0.0489133 0.0147285" quat="0.113914 0.189788 0.955073 -0.197077" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0118107 0.0086202 0.0068673" pos="0.263242 -0.0453943 -0.00110414" quat="0.203583 0.928268 0.209381 0.230287" contype="0" conaffinity="1" group="3" />
                <geom type="mesh" mesh="LElbowYaw" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="LWristRoll" pos="0.1823 0 0" quat="0.980067 -0.198669 0 0" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="LWristYaw" pos="0.1823 0 0" quat="0.969061 -0.196438 -0.0296888 -0.146459" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="LWristPitch" pos="0.1823 0 0" quat="0.961256 -0.210079 -0.126285 -0.126117" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="Phalax" pos="0.291371 0.00243528 0.0260618" quat="0.890801 -0.15321 0.393314 -0.168237" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="Phalax" pos="0.289583 -0.0203949 0.0369826" quat="0.892341 -0.117001 0.379063 -0.215289" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="Phalax" pos="0.267383 -0.0391898 0.0415015" quat="0.890552 -0.080356 0.363398 -0.261537" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="LThumb" pos="0.243973 -0.0405386 0.0193663" quat="0.281827 0.651448 -0.0765474 -0.700235" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="Phalax" pos="0.302898 -0.00520486 0.0142598" quat="0.567919 -0.0466233 0.791007 -0.222717" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="Phalax" pos="0.300854 -0.0289926 0.0255995" quat="0.576478 0.00845562 0.779509 -0.244881" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="Phalax" pos="0.278274 -0.0487203 0.0304987" quat="0.582888 0.0635031 0.765103 -0.266132" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="Phalax" pos="0.244111 -0.0495272 0.00356449" quat="0.281682 0.916703 0.0770827 -0.272709" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="PhalaxEnd" pos="0.296524 -0.0111448 -0.00169659" quat="0.0878697 0.0728655 0.969795 -0.215563" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="PhalaxEnd" pos="0.29476 -0.0338859 0.00918516" quat="0.10108 0.131572 0.964233 -0.206705" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="PhalaxEnd" pos="0.272594 -0.052594 0.0136687" quat="0.113914 0.189788 0.955073 -0.197077" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="PhalaxEnd" pos="0.259371 -0.049751 -0.00631472" quat="0.203583 0.928268 0.209381 0.230287" contype="0" conaffinity="0" group="2" mass="0" />
              </body>
            </body>
          </body>
        </body>
        <body name="RShoulderPitchLink" pos="0.005 -0.19 0" quat="0.973211 0.0851385 -0.0186124 0.212758">
          <inertial pos="0.00149 0.03299 0.00018" mass="0.69402" diaginertia="0.000570572 0.00194066 0.00201011" quat="0.509604 0.491053 0.493305 0.505787" />
          <joint name="RShoulderPitch" type="hinge" axis="0 1 0" range="-1.44478 2.22041" armature="0.01" />
          <body name="RShoulderYawLink" quat="0.976928 0 0 -0.213571">
            <inertial pos="0.09367 -0.01373 0.00103" mass="0.57151" diaginertia="0.00240317 0.00242075 0.00482392" quat="0.364899 -0.426736 -0.563856 -0.60565" />
            <joint name="RShoulderYaw" type="hinge" axis="0 0 1" range="-1.14032 0.430472" armature="0.01" />
            <geom type="box" size="0.117678 0.0505297 0.0549506" pos="0.0715285 -0.0043797 5.00679e-08" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="RShoulderYaw" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="RElbowRollLink" pos="0.205 0 0" quat="0.996195 -0.0871493 0 0">
              <inertial pos="-0.02231 0.0024 0" mass="0.39848" diaginertia="0.000178995 0.00077956 0.00080433" quat="0.705963 0.708247 0.00128557 0.00126491" />
              <joint name="RElbowRoll" type="hinge" axis="1 0 0" range="-2.0944 2.0944" armature="0.01" />
              <body name="RElbowYawLink">
                <inertial pos="0.133247 -0.00671023 0.00363278" mass="0.72992" diaginertia="0.00117336 0.00649636 0.00733602" quat="0.677398 0.732832 -0.0554189 0.0319132" />
                <joint name="RElbowYaw" type="hinge" axis="0 0 1" range="0 1.5708" armature="0.01" />
                <geom type="box" size="0.101694 0.0427822 0.0453192" pos="0.0609959 -0.00208425 -5.00679e-08" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0186938 0.030885 0.0313615" pos="0.178918 -5.65598e-05 -0.000342294" quat="0.980067 -0.198669 0 0" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.021063 0.021063 0.021063" pos="0.1823 0 0" quat="0.969061 -0.196438 -0.0296888 -0.146459" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0647621 0.0393968 0.0225349" pos="0.230416 -0.0102309 0.0147442" quat="0.961256 -0.210079 -0.126285 -0.126117" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0127254 0.00928725 0.00709605" pos="0.279289 -0.0449974 0.0372807" quat="0.890552 -0.080356 0.363398 -0.261537" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0127254 0.00928725 0.00709605" pos="0.29213 -0.0242891 0.0297953" quat="0.892341 -0.117001 0.379063 -0.215289" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0127254 0.00928725 0.00709605" pos="0.284605 0.000633245 0.0158293" quat="0.890801 -0.15321 0.393314 -0.168237" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0149763 0.0098945 0.0102179" pos="0.258376 0.00101732 -0.00367933" quat="0.212565 -0.700692 0.385665 0.561345" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0127254 0.00928725 0.00709605" pos="0.282411 -0.0506513 0.026671" quat="0.582888 0.0635031 0.765103 -0.266132" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0127254 0.00928725 0.00709605" pos="0.29529 -0.0298517 0.0191484" quat="0.576478 0.00845562 0.779509 -0.244881" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0127254 0.00928725 0.00709605" pos="0.287789 -0.00483562 0.00514132" quat="0.567919 -0.0466233 0.791007 -0.222717" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0127254 0.00928725 0.00709605" pos="0.265224 -0.00916142 -0.014828" quat="0.0125878 0.888641 -0.440185 -0.128044" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0118107 0.0086202 0.0068673" pos="0.275181 -0.0507212 0.017652" quat="0.113914 0.189788 0.955073 -0.197077" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0118107 0.0086202 0.0068673" pos="0.287652 -0.0309264 0.0105388" quat="0.10108 0.131572 0.964233 -0.206705" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0118107 0.0086202 0.0068673" pos="0.279875 -0.00694187 -0.00301679" quat="0.0878697 0.0728655 0.969795 -0.215563" contype="0" conaffinity="1" group="3" />
                <geom type="box" size="0.0118107 0.0086202 0.0068673" pos="0.27247 -0.0179182 -0.0127208" quat="0.234257 0.830666 -0.372888 0.340693" contype="0" conaffinity="1" group="3" />
                <geom type="mesh" mesh="RElbowYaw" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="RWristRoll" pos="0.1823 0 0" quat="0.980067 -0.198669 0 0" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="RWristYaw" pos="0.1823 0 0" quat="0.969061 -0.196438 -0.0296888 -0.146459" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="RWristPitch" pos="0.1823 0 0" quat="0.961256 -0.210079 -0.126285 -0.126117" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="Phalax" pos="0.276785 -0.0409977 0.044425" quat="0.890552 -0.080356 0.363398 -0.261537" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="Phalax" pos="0.289583 -0.0203949 0.0369826" quat="0.892341 -0.117001 0.379063 -0.215289" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="Phalax" pos="0.282029 0.00441918 0.0230639" quat="0.890801 -0.15321 0.393314 -0.168237" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="RThumb" pos="0.258542 0.00284165 0.00102546" quat="0.212565 -0.700692 0.385665 0.561345" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="Phalax" pos="0.287676 -0.0505282 0.0334222" quat="0.582888 0.0635031 0.765103 -0.266132" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="Phalax" pos="0.300854 -0.0289926 0.0255995" quat="0.576478 0.00845562 0.779509 -0.244881" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="Phalax" pos="0.293555 -0.00322096 0.0112619" quat="0.567919 -0.0466233 0.791007 -0.222717" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="Phalax" pos="0.259857 -0.00264546 -0.0162568" quat="0.0125878 0.888641 -0.440185 -0.128044" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="PhalaxEnd" pos="0.281996 -0.0544019 0.0165922" quat="0.113914 0.189788 0.955073 -0.197077" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="PhalaxEnd" pos="0.29476 -0.0338859 0.00918516" quat="0.10108 0.131572 0.964233 -0.206705" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="PhalaxEnd" pos="0.287181 -0.0091609 -0.00469449" quat="0.0878697 0.0728655 0.969795 -0.215563" contype="0" conaffinity="0" group="2" mass="0" />
                <geom type="mesh" mesh="PhalaxEnd" pos="0.270395 -0.0169269 -0.0201925" quat="0.234257 0.830666 -0.372888 0.340693" contype="0" conaffinity="0" group="2" mass="0" />
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="LHipYaw" joint="LHipYaw" kp="181.953" kv="4.0436" forcerange="-9.2 9.2" ctrlrange="-0.261799 0.261799" />
    <position name="LHipRoll" joint="LHipRoll" kp="181.953" kv="4.0436" forcerange="-46.6 46.6" ctrlrange="-0.261799 0.523599" />
    <position name="LHipPitch" joint="LHipPitch" kp="181.953" kv="4.0436" forcerange="-46.6 46.6" ctrlrange="-1.71042 0.401426" />
    <position name="LKneePitch" joint="LKneePitch" kp="181.953" kv="4.0436" forcerange="-38.17 38.17" ctrlrange="0 2.00713" />
    <position name="LAnklePitch" joint="LAnklePitch" kp="181.953" kv="4.0436" forcerange="-25.76 25.76" ctrlrange="-0.523599 0.785398" />
    <position name="LAnkleRoll" joint="LAnkleRoll" kp="181.953" kv="4.0436" forcerange="-25.76 25.76" ctrlrange="-0.349066 0.349066" />
    <position name="RHipYaw" joint="RHipYaw" kp="181.953" kv="4.0436" forcerange="-9.2 9.2" ctrlrange="-0.261799 0.261799" />
    <position name="RHipRoll" joint="RHipRoll" kp="181.953" kv="4.0436" forcerange="-46.6 46.6" ctrlrange="-0.523599 0.261799" />
    <position name="RHipPitch" joint="RHipPitch" kp="181.953" kv="4.0436" forcerange="-46.6 46.6" ctrlrange="-1.71042 0.401426" />
    <position name="RKneePitch" joint="RKneePitch" kp="181.953" kv="4.0436" forcerange="-38.17 38.17" ctrlrange="0 2.00713" />
    <position name="RAnklePitch" joint="RAnklePitch" kp="181.953" kv="4.0436" forcerange="-25.76 25.76" ctrlrange="-0.523599 0.785398" />
    <position name="RAnkleRoll" joint="RAnkleRoll" kp="181.953" kv="4.0436" forcerange="-25.76 25.76" ctrlrange="-0.349066 0.349066" />
    <position name="TrunkYaw" joint="TrunkYaw" kp="181.953" kv="4.0436" forcerange="-80.902 80.902" ctrlrange="-0.785398 0.785398" />
    <position name="LShoulderPitch" joint="LShoulderPitch" kp="181.953" kv="4.0436" forcerange="-19.095 19.095" ctrlrange="-1.44478 2.22041" />
    <position name="LShoulderYaw" joint="LShoulderYaw" kp="181.953" kv="4.0436" forcerange="-9.031 9.031" ctrlrange="-0.430472 1.14032" />
    <position name="LElbowRoll" joint="LElbowRoll" kp="181.953" kv="4.0436" forcerange="-7.404 7.404" ctrlrange="-2.0944 2.0944" />
    <position name="LElbowYaw" joint="LElbowYaw" kp="181.953" kv="4.0436" forcerange="-6.02 6.02" ctrlrange="-1.5708 0" />
    <position name="RShoulderPitch" joint="RShoulderPitch" kp="181.953" kv="4.0436" forcerange="-19.095 19.095" ctrlrange="-1.44478 2.22041" />
    <position name="RShoulderYaw" joint="RShoulderYaw" kp="181.953" kv="4.0436" forcerange="-9.031 9.031" ctrlrange="-1.14032 0.430472" />
    <position name="RElbowRoll" joint="RElbowRoll" kp="181.953" kv="4.0436" forcerange="-7.404 7.404" ctrlrange="-2.0944 2.0944" />
    <position name="RElbowYaw" joint="RElbowYaw" kp="181.953" kv="4.0436" forcerange="-6.02 6.02" ctrlrange="0 1.5708" />
  </actuator>
</mujoco>
