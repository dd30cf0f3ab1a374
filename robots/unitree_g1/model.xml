<mujoco model="unitree_g1">
  <compiler angle="radian" autolimits="true" inertiafromgeom="false" />
  <option timestep="0.005" integrator="implicitfast" cone="elliptic" impratio="100" />
  <asset>
    <mesh name="pelvis" file="package://g1_description/meshes/pelvis.STL" inertia="shell" />
    <mesh name="pelvis_contour_link" file="package://g1_description/meshes/pelvis_contour_link.STL" inertia="shell" />
    <mesh name="left_hip_pitch_link" file="package://g1_description/meshes/left_hip_pitch_link.STL" inertia="shell" />
    <mesh name="left_hip_roll_link" file="package://g1_description/meshes/left_hip_roll_link.STL" inertia="shell" />
    <mesh name="left_hip_yaw_link" file="package://g1_description/meshes/left_hip_yaw_link.STL" inertia="shell" />
    <mesh name="left_knee_link" file="package://g1_description/meshes/left_knee_link.STL" inertia="shell" />
    <mesh name="left_ankle_pitch_link" file="package://g1_description/meshes/left_ankle_pitch_link.STL" inertia="shell" />
    <mesh name="left_ankle_roll_link" file="package://g1_description/meshes/left_ankle_roll_link.STL" inertia="shell" />
    <mesh name="right_hip_pitch_link" file="package://g1_description/meshes/right_hip_pitch_link.STL" inertia="shell" />
    <mesh name="right_hip_roll_link" file="package://g1_description/meshes/right_hip_roll_link.STL" inertia="shell" />
    <mesh name="right_hip_yaw_link" file="package://g1_description/meshes/right_hip_yaw_link.STL" inertia="shell" />
    <mesh name="right_knee_link" file="package://g1_description/meshes/right_knee_link.STL" inertia="shell" />
    <mesh name="right_ankle_pitch_link" file="package://g1_description/meshes/right_ankle_pitch_link.STL" inertia="shell" />
    <mesh name="right_ankle_roll_link" file="package://g1_description/meshes/right_ankle_roll_link.STL" inertia="shell" />
    <mesh name="waist_yaw_link_rev_1_0" file="package://g1_description/meshes/waist_yaw_link_rev_1_0.STL" inertia="shell" />
    <mesh name="waist_roll_link_rev_1_0" file="package://g1_description/meshes/waist_roll_link_rev_1_0.STL" inertia="shell" />
    <mesh name="torso_link_rev_1_0" file="package://g1_description/meshes/torso_link_rev_1_0.STL" inertia="shell" />
    <mesh name="logo_link" file="package://g1_description/meshes/logo_link.STL" inertia="shell" />
    <mesh name="head_link" file="package://g1_description/meshes/head_link.STL" inertia="shell" />
    <mesh name="left_shoulder_pitch_link" file="package://g1_description/meshes/left_shoulder_pitch_link.STL" inertia="shell" />
    <mesh name="left_shoulder_roll_link" file="package://g1_description/meshes/left_shoulder_roll_link.STL" inertia="shell" />
    <mesh name="left_shoulder_yaw_link" file="package://g1_description/meshes/left_shoulder_yaw_link.STL" inertia="shell" />
    <mesh name="left_elbow_link" file="package://g1_description/meshes/left_elbow_link.STL" inertia="shell" />
    <mesh name="left_wrist_roll_link" file="package://g1_description/meshes/left_wrist_roll_link.STL" inertia="shell" />
    <mesh name="left_wrist_pitch_link" file="package://g1_description/meshes/left_wrist_pitch_link.STL" inertia="shell" />
    <mesh name="left_wrist_yaw_link" file="package://g1_description/meshes/left_wrist_yaw_link.STL" inertia="shell" />
    <mesh name="left_rubber_hand" file="package://g1_description/meshes/left_rubber_hand.STL" inertia="shell" />
    <mesh name="right_shoulder_pitch_link" file="package://g1_description/meshes/right_shoulder_pitch_link.STL" inertia="shell" />
    <mesh name="right_shoulder_roll_link" file="package://g1_description/meshes/right_shoulder_roll_link.STL" inertia="shell" />
    <mesh name="right_shoulder_yaw_link" file="package://g1_description/meshes/right_shoulder_yaw_link.STL" inertia="shell" />
    <mesh name="right_elbow_link" file="package://g1_description/meshes/right_elbow_link.STL" inertia="shell" />
    <mesh name="right_wrist_roll_link" file="package://g1_description/meshes/right_wrist_roll_link.STL" inertia="shell" />
    <mesh name="right_wrist_pitch_link" file="package://g1_description/meshes/right_wrist_pitch_link.STL" inertia="shell" />
    <mesh name="right_wrist_yaw_link" file="package://g1_description/meshes/right_wrist_yaw_link.STL" inertia="shell" />
    <mesh name="right_rubber_hand" file="package://g1_description/meshes/right_rubber_hand.STL" inertia="shell" />
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.05" contype="1" conaffinity="0" rgba="0.8 0.8 0.8 1" />
    <body name="pelvis" pos="0 0 0.791864">
      <freejoint name="root" />
      <inertial pos="0 0 -0.0760301" mass="3.814" diaginertia="0.0079185 0.00931478 0.0105549" quat="0.706825 0 -0.707388 0" />
      <geom type="box" size="0.0597817 0.0677927 0.0624583" pos="0.00167941 2.86698e-05 -0.0898505" contype="0" conaffinity="1" group="3" />
      <geom type="mesh" mesh="pelvis" contype="0" conaffinity="0" group="2" mass="0" />
      <geom type="mesh" mesh="pelvis_contour_link" contype="0" conaffinity="0" group="2" mass="0" />
      <body name="left_hip_pitch_link" pos="0 0.064452 -0.1027">
        <inertial pos="0.002741 0.047791 -0.02606" mass="1.35" diaginertia="0.00116212 0.00153422 0.00181517" quat="0.696584 0.229164 -0.653796 -0.186565" />
        <joint name="left_hip_pitch_joint" type="hinge" axis="0 1 0" range="-2.5307 2.8798" armature="0.01" />
        <geom type="box" size="0.035 0.0498394 0.0560836" pos="-0.00266561 0.0491177 -0.0239927" quat="0.00674068 0.996156 -0.000590966 0.0873384" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="left_hip_pitch_link" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="left_hip_roll_link" pos="0 0.052 -0.030465" quat="0.996179 0 -0.0873386 0">
          <inertial pos="0.029812 -0.001045 -0.087934" mass="1.52" diaginertia="0.00148755 0.00241169 0.00254986" quat="0.836779 -0.0285664 -0.546051 -0.0285385" />
          <joint name="left_hip_roll_joint" type="hinge" axis="1 0 0" range="-0.5236 2.9671" armature="0.01" />
          <geom type="box" size="0.0532396 0.0489454 0.0853044" pos="0.0269208 -0.000171173 -0.0388197" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="left_hip_roll_link" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="left_hip_yaw_link" pos="0.025001 0 -0.12412">
            <inertial pos="-0.057709 -0.010981 -0.15078" mass="1.702" diaginertia="0.00160139 0.00717575 0.00776166" quat="0.643115 -0.582712 -0.419216 -0.266661" />
            <joint name="left_hip_yaw_joint" type="hinge" axis="0 0 1" range="-2.7576 2.7576" armature="0.01" />
            <geom type="box" size="0.0443826 0.056306 0.13204" pos="-0.0371921 -0.000978493 -0.104741" quat="0.150512 -0.6923 -0.689547 0.150306" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="left_hip_yaw_link" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="left_knee_link" pos="-0.078273 0.0021489 -0.17734" quat="0.996179 0 0.0873386 0">
              <inertial pos="0.005457 0.003964 -0.12074" mass="1.932" diaginertia="0.00146458 0.0112778 0.0113804" quat="0.24699 -0.664145 -0.293334 -0.641765" />
              <joint name="left_knee_joint" type="hinge" axis="0 1 0" range="-0.087267 2.8798" armature="0.01" />
              <geom type="box" size="0.0519081 0.0358496 0.177561" pos="0.0120115 -3.68617e-05 -0.137512" contype="0" conaffinity="1" group="3" />
              <geom type="mesh" mesh="left_knee_link" contype="0" conaffinity="0" group="2" mass="0" />
              <body name="left_ankle_pitch_link" pos="0 -9.4445e-05 -0.30001">
                <inertial pos="-0.007269 0 0.011137" mass="0.074" diaginertia="6.9195e-06 1.40805e-05 1.89e-05" quat="0.687504 0.687504 -0.165342 0.165342" />
                <joint name="left_ankle_pitch_joint" type="hinge" axis="0 1 0" range="-0.87267 0.5236" armature="0.01" />
                <geom type="box" size="0.018 0.00650001 0.0187239" pos="-0.00649999 5.78223e-05 -0.00583397" contype="0" conaffinity="1" group="3" />
                <geom type="mesh" mesh="left_ankle_pitch_link" contype="0" conaffinity="0" group="2" mass="0" />
                <body name="left_ankle_roll_link" pos="0 0 -0.017558">
                  <inertial pos="0.026505 0 -0.016425" mass="0.608" diaginertia="0.000217621 0.0016161 0.00167218" quat="0.999528 0.000777859 0.0307001 -9.74921e-05" />
                  <joint name="left_ankle_roll_joint" type="hinge" axis="1 0 0" range="-0.2618 0.2618" armature="0.01" />
                  <geom name="left_ankle_roll_link" type="box" size="0.09 0.035 0.01" pos="0.035 0 -0.025" contype="0" conaffinity="1" condim="3" friction="0.8 0.005 0.0001" group="3" />
                  <geom type="mesh" mesh="left_ankle_roll_link" contype="0" conaffinity="0" group="2" mass="0" />
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="right_hip_pitch_link" pos="0 -0.064452 -0.1027">
        <inertial pos="0.002741 -0.047791 -0.02606" mass="1.35" diaginertia="0.00116212 0.00153422 0.00181517" quat="0.696584 -0.229164 -0.653796 0.186565" />
        <joint name="right_hip_pitch_joint" type="hinge" axis="0 1 0" range="-2.5307 2.8798" armature="0.01" />
        <geom type="box" size="0.035 0.0494054 0.0563973" pos="-0.00271453 -0.0494054 -0.0237159" quat="0.0873404 0 0.996179 0" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="right_hip_pitch_link" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="right_hip_roll_link" pos="0 -0.052 -0.030465" quat="0.996179 0 -0.0873386 0">
          <inertial pos="0.029812 0.001045 -0.087934" mass="1.52" diaginertia="0.00148755 0.00241169 0.00254986" quat="0.836779 0.0285664 -0.546051 0.0285385" />
          <joint name="right_hip_roll_joint" type="hinge" axis="1 0 0" range="-2.9671 0.5236" armature="0.01" />
          <geom type="box" size="0.0532396 0.0489454 0.0853044" pos="0.0269208 0.000171173 -0.0388197" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="right_hip_roll_link" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="right_hip_yaw_link" pos="0.025001 0 -0.12412">
            <inertial pos="-0.057709 0.010981 -0.15078" mass="1.702" diaginertia="0.00160139 0.00717575 0.00776166" quat="0.582712 -0.643115 -0.266661 -0.419216" />
            <joint name="right_hip_yaw_joint" type="hinge" axis="0 0 1" range="-2.7576 2.7576" armature="0.01" />
            <geom type="box" size="0.0443826 0.056306 0.13204" pos="-0.0371921 0.000978493 -0.104741" quat="0.150512 0.6923 -0.689547 -0.150306" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="right_hip_yaw_link" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="right_knee_link" pos="-0.078273 -0.0021489 -0.17734" quat="0.996179 0 0.0873386 0">
              <inertial pos="0.005457 -0.003964 -0.12074" mass="1.932" diaginertia="0.00146452 0.0112843 0.011374" quat="0.661196 -0.245709 -0.644744 -0.294538" />
              <joint name="right_knee_joint" type="hinge" axis="0 1 0" range="-0.087267 2.8798" armature="0.01" />
              <geom type="box" size="0.0519081 0.035848 0.177561" pos="0.0120115 3.48222e-05 -0.137512" contype="0" conaffinity="1" group="3" />
              <geom type="mesh" mesh="right_knee_link" contype="0" conaffinity="0" group="2" mass="0" />
              <body name="right_ankle_pitch_link" pos="0 9.4445e-05 -0.30001">
                <inertial pos="-0.007269 0 0.011137" mass="0.074" diaginertia="6.9195e-06 1.40805e-05 1.89e-05" quat="0.687504 0.687504 -0.165342 0.165342" />
                <joint name="right_ankle_pitch_joint" type="hinge" axis="0 1 0" range="-0.87267 0.5236" armature="0.01" />
                <geom type="box" size="0.018 0.00650001 0.0187239" pos="-0.00649999 -5.78223e-05 -0.00583397" contype="0" conaffinity="1" group="3" />
                <geom type="mesh" mesh="right_ankle_pitch_link" contype="0" conaffinity="0" group="2" mass="0" />
                <body name="right_ankle_roll_link" pos="0 0 -0.017558">
                  <inertial pos="0.026505 0 -0.016425" mass="0.608" diaginertia="0.000217621 0.0016161 0.00167218" quat="0.999528 -0.000777859 0.0307001 9.74921e-05" />
                  <joint name="right_ankle_roll_joint" type="hinge" axis="1 0 0" range="-0.2618 0.2618" armature="0.01" />
                  <geom name="right_ankle_roll_link" type="box" size="0.09 0.035 0.01" pos="0.035 0 -0.025" contype="0" conaffinity="1" condim="3" friction="0.8 0.005 0.0001" group="3" />
                  <geom type="mesh" mesh="right_ankle_roll_link" contype="0" conaffinity="0" group="2" mass="0" />
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="waist_yaw_link">
        <inertial pos="-0.00181063 0.000333557 0.22109" mass="8.117" diaginertia="0.0275808 0.121851 0.13384" quat="0.718813 0.000951755 -0.695202 0.00109719" />
        <joint name="waist_yaw_joint" type="hinge" axis="0 0 1" range="-2.618 2.618" armature="0.01" />
        <geom type="box" size="0.0751987 0.107685 0.160623" pos="0.00458405 -0.000337515 0.195449" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.0746985 0.0746542 0.0145971" pos="0.00212442 0.000145871 0.271576" contype="0" conaffinity="1" group="3" />
        <geom type="box" size="0.0701701 0.0777956 0.102888" pos="0.0038139 2.10181e-05 0.427684" contype="0" conaffinity="1" group="3" />
        <geom type="mesh" mesh="waist_yaw_link_rev_1_0" contype="0" conaffinity="0" group="2" mass="0" />
        <geom type="mesh" mesh="waist_roll_link_rev_1_0" pos="-0.0039635 0 0.044" contype="0" conaffinity="0" group="2" mass="0" />
        <geom type="mesh" mesh="torso_link_rev_1_0" pos="-0.0039635 0 0.044" contype="0" conaffinity="0" group="2" mass="0" />
        <geom type="mesh" mesh="logo_link" contype="0" conaffinity="0" group="2" mass="0" />
        <geom type="mesh" mesh="head_link" contype="0" conaffinity="0" group="2" mass="0" />
        <body name="left_shoulder_pitch_link" pos="-7.2e-06 0.10022 0.29178" quat="0.990264 0.139201 1.38722e-05 -9.86868e-05">
          <inertial pos="0 0.035892 -0.011628" mass="0.718" diaginertia="0.000406394 0.000432842 0.000465864" quat="0.491648 -0.23185 -0.473199 -0.693261" />
          <joint name="left_shoulder_pitch_joint" type="hinge" axis="0 1 0" range="-3.0892 2.6704" armature="0.01" />
          <geom type="box" size="0.03 0.03 0.025" pos="0 0.04 -0.01" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="left_shoulder_pitch_link" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="left_shoulder_roll_link" pos="0 0.038 -0.013831" quat="0.990268 -0.139172 0 0">
            <inertial pos="-0.000227 0.00727 -0.063243" mass="0.643" diaginertia="0.000388977 0.000618011 0.000691311" quat="0.490012 -0.49084 -0.517762 -0.500886" />
            <joint name="left_shoulder_roll_joint" type="hinge" axis="1 0 0" range="-1.5882 2.2515" armature="0.01" />
            <geom type="box" size="0.03 0.03 0.015" pos="-0.004 0.006 -0.053" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="left_shoulder_roll_link" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="left_shoulder_yaw_link" pos="0 0.00624 -0.1032">
              <inertial pos="0.010773 -0.002949 -0.072009" mass="0.734" diaginertia="0.000400661 0.00103217 0.00106187" quat="0.417653 -0.458831 -0.554101 -0.554989" />
              <joint name="left_shoulder_yaw_joint" type="hinge" axis="0 0 1" range="-2.618 2.618" armature="0.01" />
              <geom type="box" size="0.0405928 0.0372594 0.0726355" pos="0.00778206 -0.00415307 -0.0410614" contype="0" conaffinity="1" group="3" />
              <geom type="mesh" mesh="left_shoulder_yaw_link" contype="0" conaffinity="0" group="2" mass="0" />
              <body name="left_elbow_link" pos="0.015783 0 -0.080518">
                <inertial pos="0.064956 0.004454 -0.010062" mass="0.6" diaginertia="0.000259353 0.000421612 0.000443035" quat="0.658024 0.724262 -0.108148 -0.175365" />
                <joint name="left_elbow_joint" type="hinge" axis="0 1 0" range="-1.0472 2.0944" armature="0.01" />
                <geom type="box" size="0.0648876 0.0330162 0.0376027" pos="0.0351125 0.00176092 -0.00782758" contype="0" conaffinity="1" group="3" />
                <geom type="mesh" mesh="left_elbow_link" contype="0" conaffinity="0" group="2" mass="0" />
                <body name="left_wrist_roll_link" pos="0.1 0.00188791 -0.01">
                  <inertial pos="0.0854369 -0.00054105 -0.000156155" mass="0.824071" diaginertia="0.000365676 0.00295836 0.00302469" quat="0.686057 0.72752 -0.00533394 0.00356377" />
                  <joint name="left_wrist_roll_joint" type="hinge" axis="1 0 0" range="-1.97222 1.97222" armature="0.01" />
                  <geom type="box" size="0.0279965 0.0302471 0.03" pos="0.0279965 -0.000247134 0" contype="0" conaffinity="1" group="3" />
                  <geom type="box" size="0.0515 0.0284907 0.0284907" pos="0.061 0 0" contype="0" conaffinity="1" group="3" />
                  <geom type="box" size="0.0297464 0.0269323 0.0302471" pos="0.0957538 0.00306775 -0.000247097" contype="0" conaffinity="1" group="3" />
                  <geom type="mesh" mesh="left_wrist_roll_link" contype="0" conaffinity="0" group="2" mass="0" />
                  <geom type="mesh" mesh="left_wrist_pitch_link" pos="0.038 0 0" contype="0" conaffinity="0" group="2" mass="0" />
                  <geom type="mesh" mesh="left_wrist_yaw_link" pos="0.084 0 0" contype="0" conaffinity="0" group="2" mass="0" />
                  <geom type="mesh" mesh="left_rubber_hand" pos="0.1255 0.003 0" contype="0" conaffinity="0" group="2" mass="0" />
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="right_shoulder_pitch_link" pos="-7.2e-06 -0.10021 0.29178" quat="0.990264 -0.139201 1.38722e-05 9.86868e-05">
          <inertial pos="0 -0.035892 -0.011628" mass="0.718" diaginertia="0.000406394 0.000432842 0.000465864" quat="0.23185 -0.491648 -0.693261 -0.473199" />
          <joint name="right_shoulder_pitch_joint" type="hinge" axis="0 1 0" range="-3.0892 2.6704" armature="0.01" />
          <geom type="box" size="0.03 0.03 0.025" pos="0 -0.04 -0.01" quat="0.707107 0 0.707107 0" contype="0" conaffinity="1" group="3" />
          <geom type="mesh" mesh="right_shoulder_pitch_link" contype="0" conaffinity="0" group="2" mass="0" />
          <body name="right_shoulder_roll_link" pos="0 -0.038 -0.013831" quat="0.990268 0.139172 0 0">
            <inertial pos="-0.000227 -0.00727 -0.063243" mass="0.643" diaginertia="0.000388977 0.000618011 0.000691311" quat="0.49084 -0.490012 -0.500886 -0.517762" />
            <joint name="right_shoulder_roll_joint" type="hinge" axis="1 0 0" range="-2.2515 1.5882" armature="0.01" />
            <geom type="box" size="0.03 0.03 0.015" pos="-0.004 -0.006 -0.053" contype="0" conaffinity="1" group="3" />
            <geom type="mesh" mesh="right_shoulder_roll_link" contype="0" conaffinity="0" group="2" mass="0" />
            <body name="right_shoulder_yaw_link" pos="0 -0.00624 -0.1032">
              <inertial pos="0.010773 0.002949 -0.072009" mass="0.734" diaginertia="0.000400661 0.00103217 0.00106187" quat="0.458831 -0.417653 -0.554989 -0.554101" />
              <joint name="right_shoulder_yaw_joint" type="hinge" axis="0 0 1" range="-2.618 2.618" armature="0.01" />
              <geom type="box" size="0.0405928 0.0372594 0.0726355" pos="0.00778206 0.00415307 -0.0410614" contype="0" conaffinity="1" group="3" />
              <geom type="mesh" mesh="right_shoulder_yaw_link" contype="0" conaffinity="0" group="2" mass="0" />
              <body name="right_elbow_link" pos="0.015783 0 -0.080518">
                <inertial pos="0.064956 -0.004454 -0.010062" mass="0.6" diaginertia="0.000259353 0.000421612 0.000443035" quat="0.724262 0.658024 0.175365 0.108148" />
                <joint name="right_elbow_joint" type="hinge" axis="0 1 0" range="-1.0472 2.0944" armature="0.01" />
                <geom type="box" size="0.0648876 0.0330162 0.0376027" pos="0.0351125 -0.00176092 -0.00782758" contype="0" conaffinity="1" group="3" />
                <geom type="mesh" mesh="right_elbow_link" contype="0" conaffinity="0" group="2" mass="0" />
                <body name="right_wrist_roll_link" pos="0.1 -0.00188791 -0.01">
                  <inertial pos="0.0854369 0.00054105 -0.000156155" mass="0.824071" diaginertia="0.000365676 0.00295836 0.00302469" quat="0.72752 0.686057 -0.00356377 0.00533394" />
                  <joint name="right_wrist_roll_joint" type="hinge" axis="1 0 0" range="-1.97222 1.97222" armature="0.01" />
                  <geom type="box" size="0.0279965 0.0302471 0.03" pos="0.0279965 0.000247134 0" contype="0" conaffinity="1" group="3" />
                  <geom type="box" size="0.0515 0.0284907 0.0284907" pos="0.061 0 0" contype="0" conaffinity="1" group="3" />
                  <geom type="box" size="0.0297464 0.0269323 0.0302471" pos="0.0957538 -0.00306774 -0.000247097" contype="0" conaffinity="1" group="3" />
                  <geom type="mesh" mesh="right_wrist_roll_link" contype="0" conaffinity="0" group="2" mass="0" />
                  <geom type="mesh" mesh="right_wrist_pitch_link" pos="0.038 0 0" contype="0" conaffinity="0" group="2" mass="0" />
                  <geom type="mesh" mesh="right_wrist_yaw_link" pos="0.084 0 0" contype="0" conaffinity="0" group="2" mass="0" />
                  <geom type="mesh" mesh="right_rubber_hand" pos="0.1255 -0.003 0" contype="0" conaffinity="0" group="2" mass="0" />
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="left_hip_pitch_joint" joint="left_hip_pitch_joint" kp="45" kv="1" forcerange="-88 88" ctrlrange="-2.5307 2.8798" />
    <position name="left_hip_roll_joint" joint="left_hip_roll_joint" kp="45" kv="1" forcerange="-139 139" ctrlrange="-0.5236 2.9671" />
    <position name="left_hip_yaw_joint" joint="left_hip_yaw_joint" kp="45" kv="1" forcerange="-88 88" ctrlrange="-2.7576 2.7576" />
    <position name="left_knee_joint" joint="left_knee_joint" kp="45" kv="1" forcerange="-139 139" ctrlrange="-0.087267 2.8798" />
    <position name="left_ankle_pitch_joint" joint="left_ankle_pitch_joint" kp="45" kv="1" forcerange="-35 35" ctrlrange="-0.87267 0.5236" />
    <position name="left_ankle_roll_joint" joint="left_ankle_roll_joint" kp="45" kv="1" forcerange="-35 35" ctrlrange="-0.2618 0.2618" />
    <position name="right_hip_pitch_joint" joint="right_hip_pitch_joint" kp="45" kv="1" forcerange="-88 88" ctrlrange="-2.5307 2.8798" />
    <position name="right_hip_roll_joint" joint="right_hip_roll_joint" kp="45" kv="1" forcerange="-139 139" ctrlrange="-2.9671 0.5236" />
    <position name="right_hip_yaw_joint" joint="right_hip_yaw_joint" kp="45" kv="1" forcerange="-88 88" ctrlrange="-2.7576 2.7576" />
    <position name="right_knee_joint" joint="right_knee_joint" kp="45" kv="1" forcerange="-139 139" ctrlrange="-0.087267 2.8798" />
    <position name="right_ankle_pitch_joint" joint="right_ankle_pitch_joint" kp="45" kv="1" forcerange="-35 35" ctrlrange="-0.87267 0.5236" />
    <position name="right_ankle_roll_joint" joint="right_ankle_roll_joint" kp="45" kv="1" forcerange="-35 35" ctrlrange="-0.2618 0.2618" />
    <position name="waist_yaw_joint" joint="waist_yaw_joint" kp="45" kv="1" forcerange="-88 88" ctrlrange="-2.618 2.618" />
    <position name="left_shoulder_pitch_joint" joint="left_shoulder_pitch_joint" kp="45" kv="1" forcerange="-25 25" ctrlrange="-3.0892 2.6704" />
    <position name="left_shoulder_roll_joint" joint="left_shoulder_roll_joint" kp="45" kv="1" forcerange="-25 25" ctrlrange="-1.5882 2.2515" />
    <position name="left_shoulder_yaw_joint" joint="left_shoulder_yaw_joint" kp="45" kv="1" forcerange="-25 25" ctrlrange="-2.618 2.618" />
    <position name="left_elbow_joint" joint="left_elbow_joint" kp="45" kv="1" forcerange="-25 25" ctrlrange="-1.0472 2.0944" />
    <position name="left_wrist_roll_joint" joint="left_wrist_roll_joint" kp="45" kv="1" forcerange="-25 25" ctrlrange="-1.97222 1.97222" />
    <position name="right_shoulder_pitch_joint" joint="right_shoulder_pitch_joint" kp="45" kv="1" forcerange="-25 25" ctrlrange="-3.0892 2.6704" />
    <position name="right_shoulder_roll_joint" joint="right_shoulder_roll_joint" kp="45" kv="1" forcerange="-25 25" ctrlrange="-2.2515 1.5882" />
    <position name="right_shoulder_yaw_joint" joint="right_shoulder_yaw_joint" kp="45" kv="1" forcerange="-25 25" ctrlrange="-2.618 2.618" />
    <position name="right_elbow_joint" joint="right_elbow_joint" kp="45" kv="1" forcerange="-25 25" ctrlrange="-1.0472 2.0944" />
    <position name="right_wrist_roll_joint" joint="right_wrist_roll_joint" kp="45" kv="1" forcerange="-25 25" ctrlrange="-1.97222 1.97222" />
  </actuator>
</mujoco>
