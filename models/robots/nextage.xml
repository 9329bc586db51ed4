<!--
  Kawada NEXTAGE OPEN (dual arm, 15 axes), MJCF for MuJoCo 2.2.2.

  Kinematics, limits, damping, masses and inertias: nextage_description/urdf/NextageOpen.urdf
  (tork-a/rtmros_nextage e605274), cross-checked with the hrpsys VRML model, as collected in
  data/robots/nextage_kinematics.yaml. Geometry: primitive geoms sized from the per-link mesh
  bounding boxes of that file (the meshes are Kawada's copyrighted model and are not used). Body
  frames equal the URDF link frames; the 15 deg shoulder roll is the quat of the J0 bodies.

  Notes and deliberate choices:
  - WAIST is fixed to the world at z 0.97 (the stand's height, VRML "WAIST translation 0 0 0.97").
    Its URDF mass (1000 kg placeholder) is kept; it has no effect on a fixed body.
  - HEAD_JOINT1_Link keeps the URDF's placeholder inertia (1e-3 diagonal at the origin).
  - armature 0.01 on every joint (the VRML rotorInertia 0.5 is a motor-side figure without its gear
    ratio, so it is not used).
  - The hand (tool changer + chuck hand, VRML parts in the J5 frame) is a jointless child body
    "?ARM_hand" with massless geoms: J5 keeps the URDF mass (which includes the hand), and the
    wrist force/torque sensor on the hand body reads only external (contact) wrenches.
  - Tool site "tool" (right hand) / "tool_l" at the derived hand tip (-0.199, 0, 0) of J5, oriented
    by the project's tool-frame convention (z = approach direction = -x of J5, y = J5 y).
  - No keyframe (a keyframe's qpos length breaks when the model is composed with a scene): the
    init pose HIRONX._InitialPose (SRDF init_rtm) of both arms is in configs/robots/nextage.yaml
    (IK joints' home, the parked left arm's posture).
  Robot geoms use contype 1 / conaffinity 0: they touch the floor and scene objects, not each other.
-->
<mujoco model="nextage">
  <compiler angle="radian"/>
  <option timestep="0.002" integrator="implicit"/>
  <size njmax="500" nconmax="100"/>

  <visual>
    <global offwidth="1280" offheight="960"/>
    <quality shadowsize="4096"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.62 0.70 0.80" rgb2="0.12 0.14 0.18"
             width="256" height="256"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.32 0.34 0.37" rgb2="0.26 0.28 0.30"
             width="512" height="512"/>
    <material name="floor" texture="grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="white" rgba="0.96 0.96 0.95 1"/>
    <material name="shell" rgba="0.86 0.87 0.88 1"/>
    <material name="joint" rgba="0.55 0.57 0.60 1"/>
    <material name="stand" rgba="0.30 0.31 0.33 1"/>
    <material name="dark" rgba="0.16 0.17 0.19 1"/>
    <material name="lens" rgba="0.05 0.05 0.06 1"/>
  </asset>

  <default>
    <geom contype="1" conaffinity="0" material="white"/>
    <default class="visual">
      <geom contype="0" conaffinity="0"/>
    </default>
    <default class="pd">
      <general biastype="affine" ctrllimited="true" forcelimited="true"/>
    </default>
    <site group="3"/>
  </default>

  <worldbody>
    <light name="key" pos="1.5 -1.5 3" dir="-0.5 0.5 -1" directional="true" diffuse="0.7 0.7 0.7"
           castshadow="true"/>
    <light name="fill" pos="-1 1 2.5" dir="0.4 -0.4 -1" directional="true" diffuse="0.3 0.3 0.3"
           castshadow="false"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="floor" contype="1" conaffinity="1"/>

    <body name="WAIST" pos="0 0 0.97">
      <inertial pos="0 0 0" mass="1000" diaginertia="20 20 20"/>
      <!-- bbox x -0.477..0.111, y +-0.294, z -0.970..0.230: the stand and the lower torso -->
      <geom name="stand" type="box" size="0.294 0.294 0.42" pos="-0.183 0 -0.55" material="stand"/>
      <geom name="stand_top" type="box" size="0.25 0.25 0.01" pos="-0.16 0 -0.12" material="dark"/>
      <geom name="waist" type="cylinder" size="0.11 0.175" pos="-0.03 0 0.055" material="shell"/>

      <body name="CHEST_JOINT0_Link" pos="0 0 0">
        <joint name="CHEST_JOINT0" type="hinge" axis="0 0 1" limited="true"
               range="-2.84489 2.84489" damping="0.2" armature="0.01"/>
        <inertial pos="0 0 0" mass="3.0"
                  fullinertia="0.0639575 0.0310845 0.0501107 -0.00022833 0.00011172 6.48e-05"/>
        <!-- bbox x -0.187..0.085, y -0.222..0.223, z 0.230..0.554 -->
        <geom name="chest" type="box" size="0.136 0.13 0.162" pos="-0.051 0 0.392"/>
        <geom name="shoulder_cover_r" type="box" size="0.07 0.045 0.06" pos="-0.03 -0.177 0.49"/>
        <geom name="shoulder_cover_l" type="box" size="0.07 0.045 0.06" pos="-0.03 0.177 0.49"/>
        <geom name="chest_panel" class="visual" type="box" size="0.004 0.08 0.06" pos="0.086 0 0.36"
              material="joint"/>

        <body name="HEAD_JOINT0_Link" pos="0 0 0.5695">
          <joint name="HEAD_JOINT0" type="hinge" axis="0 0 1" limited="true"
                 range="-1.22173 1.22173" damping="0.2" armature="0.01"/>
          <inertial pos="-2.292e-05 0.00547848 -0.00784016" mass="0.317929"
                    fullinertia="0.00027682 0.00013009 0.00020954 3.0e-08 -3.3e-07 -1.092e-05"/>
          <!-- bbox x -0.054..0.029, y -0.029..0.043, z -0.028..0.023 -->
          <geom name="neck" type="box" size="0.0415 0.036 0.0255" pos="-0.0125 0.007 -0.0025"
                material="joint"/>
          <body name="HEAD_JOINT1_Link" pos="0 0 0">
            <joint name="HEAD_JOINT1" type="hinge" axis="0 1 0" limited="true"
                   range="-0.349066 1.22173" damping="0.2" armature="0.01"/>
            <inertial pos="0 0 0" mass="0.0808593" diaginertia="1.0e-3 1.0e-3 1.0e-3"/>
            <!-- bbox x -0.155..0.084, y +-0.109, z -0.020..0.188 -->
            <geom name="head" type="box" size="0.1195 0.109 0.104" pos="-0.0355 0 0.084"/>
            <geom name="head_eye_r" class="visual" type="cylinder" size="0.028 0.006"
                  pos="0.086 -0.069754 0.095" quat="0.7071068 0 0.7071068 0" material="lens"/>
            <geom name="head_eye_l" class="visual" type="cylinder" size="0.028 0.006"
                  pos="0.086 0.069754 0.095" quat="0.7071068 0 0.7071068 0" material="lens"/>
            <site name="camera_head_r" pos="0.059959 -0.069754 0.095"/>
            <site name="camera_head_l" pos="0.059959 0.069754 0.095"/>
          </body>
        </body>

      <body name="RARM_JOINT0_Link" pos="0 -0.145 0.370296" quat="0.991444886682765 0.13052599997931216 0 0">
        <joint name="RARM_JOINT0" type="hinge" axis="0 0 1" limited="true"
               range="-1.53589 1.53589" damping="0.2" armature="0.01"/>
        <inertial pos="-0.00226388 0.00521383 0.0156081" mass="1.32626"
                  fullinertia="0.00207537 0.00240295 0.00141912 -0.00011276 8.927e-05 4.57e-05"/>
        <!-- bbox min -0.045 -0.054 -0.061, max 0.042 0.039 0.095 -->
        <geom type="cylinder" size="0.044 0.078" pos="0 -0.0075 0.017" material="shell"/>
        <body name="RARM_JOINT1_Link" pos="0 0 0">
          <joint name="RARM_JOINT1" type="hinge" axis="0 1 0" limited="true"
                 range="-2.44346 1.0472" damping="0.2" armature="0.01"/>
          <inertial pos="-5.236e-05 -0.0583134 -0.107061" mass="1.14898"
                    fullinertia="0.0154168 0.0147117 0.0012658 -9.95417e-07 3.38147e-06 -0.00213719"/>
          <!-- bbox min -0.081 -0.19 -0.285, max 0.036 -0.04 0.036 -->
          <geom type="cylinder" size="0.036 0.075" pos="0 -0.115 0" quat="0.7071068 0.7071068 0 0" material="joint"/>
          <geom type="box" size="0.048 0.07 0.115" pos="-0.025 -0.115 -0.135" material="white"/>
          <geom type="box" size="0.035 0.055 0.05" pos="-0.045 -0.115 -0.235" material="white"/>
          <body name="RARM_JOINT2_Link" pos="0 -0.095 -0.25">
            <joint name="RARM_JOINT2" type="hinge" axis="0 1 0" limited="true"
                   range="-2.75762 0" damping="0.2" armature="0.01"/>
            <inertial pos="-2.254e-05 -0.00167107 -0.0715116" mass="0.577518"
                      fullinertia="0.00143966 0.00141763 0.0001972 3e-07 1.2e-06 7.596e-05"/>
            <!-- bbox min -0.069 -0.084 -0.153, max 0.035 0.041 0.035 -->
            <geom type="cylinder" size="0.035 0.0625" pos="0 -0.0215 0" quat="0.7071068 0.7071068 0 0" material="joint"/>
            <geom type="box" size="0.045 0.042 0.07" pos="-0.022 -0.021 -0.083" material="white"/>
            <body name="RARM_JOINT3_Link" pos="-0.03 0 0">
              <joint name="RARM_JOINT3" type="hinge" axis="0 0 1" limited="true"
                     range="-2.87979 1.8326" damping="0.2" armature="0.01"/>
              <inertial pos="-1.788e-05 0.00395812 -0.20273" mass="0.457418"
                        fullinertia="0.00069205 0.00068903 0.00013509 -3e-08 5.2e-07 1.915e-05"/>
              <!-- bbox min -0.036 -0.063 -0.258, max 0.036 0.036 -0.14 -->
              <geom type="cylinder" size="0.036 0.059" pos="0 0 -0.199" material="shell"/>
              <geom type="box" size="0.028 0.02 0.05" pos="0 -0.043 -0.2" material="shell"/>
              <body name="RARM_JOINT4_Link" pos="0 0 -0.235">
                <joint name="RARM_JOINT4" type="hinge" axis="0 1 0" limited="true"
                       range="-1.74533 1.74533" damping="0.2" armature="0.01"/>
                <inertial pos="0.00243131 -0.00379733 -0.0577036" mass="0.418434"
                          fullinertia="0.00052016 0.00050569 0.00014004 -1.69e-06 7.9e-06 5.377e-05"/>
                <!-- bbox min -0.041 -0.071 -0.116, max 0.033 0.026 0.024 -->
                <geom type="cylinder" size="0.03 0.0485" pos="0 -0.0225 0" quat="0.7071068 0.7071068 0 0" material="joint"/>
                <geom type="box" size="0.035 0.033 0.045" pos="-0.005 -0.007 -0.068" material="white"/>
                <body name="RARM_JOINT5_Link" pos="-0.047 0 -0.09">
                  <joint name="RARM_JOINT5" type="hinge" axis="1 0 0" limited="true"
                         range="-2.84489 2.84489" damping="0.2" armature="0.01"/>
                  <inertial pos="-0.048476 3.2e-06 -0.0388988" mass="1.05156"
                            fullinertia="0.00194072 0.00209392 0.00035788 -1.1e-07 -0.00042482 -1.2e-07"/>
                  <!-- bbox min -0.199 -0.055 -0.094, max 0.038 0.055 0.035 -->
                  <geom type="cylinder" size="0.022" fromto="0 0 0 0.038 0 0" material="joint"/>
                  <body name="RARM_hand" pos="0 0 0">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                    <!-- ToolChanger x -0.065..0, ChuckHand x -0.199..-0.065, y +-0.055, z -0.053..0.035 -->
                    <geom mass="0" name="RARM_tool_changer" type="box" size="0.0325 0.0335 0.045" pos="-0.0325 0.0035 -0.015" material="joint"/>
                    <geom mass="0" name="RARM_palm" type="box" size="0.0475 0.055 0.044" pos="-0.1125 0 -0.009" material="white"/>
                    <geom mass="0" name="RARM_finger_a" type="box" size="0.0195 0.008 0.022" pos="-0.1795 -0.035 -0.009" material="dark"/>
                    <geom mass="0" name="RARM_finger_b" type="box" size="0.0195 0.008 0.022" pos="-0.1795 0.035 -0.009" material="dark"/>
                    <geom mass="0" class="visual" type="cylinder" size="0.014 0.012" pos="-0.07 0 -0.078" material="lens"/>
                    <site name="tool" pos="-0.199 0 0" quat="0.7071068 0 -0.7071068 0"/>
                    <site name="wrist_ft" pos="0 0 0" quat="0.7071068 0 -0.7071068 0"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="LARM_JOINT0_Link" pos="0 0.145 0.370296" quat="0.991444886682765 -0.13052599997931216 0 0">
        <joint name="LARM_JOINT0" type="hinge" axis="0 0 1" limited="true"
               range="-1.53589 1.53589" damping="0.2" armature="0.01"/>
        <inertial pos="-0.00226388 -0.00521383 0.0156081" mass="1.32626"
                  fullinertia="0.00207537 0.00240295 0.00141912 0.00011276 8.927e-05 -4.57e-05"/>
        <!-- bbox min -0.045 -0.039 -0.061, max 0.042 0.054 0.095 -->
        <geom type="cylinder" size="0.044 0.078" pos="0 0.0075 0.017" material="shell"/>
        <body name="LARM_JOINT1_Link" pos="0 0 0">
          <joint name="LARM_JOINT1" type="hinge" axis="0 1 0" limited="true"
                 range="-2.44346 1.0472" damping="0.2" armature="0.01"/>
          <inertial pos="-5.236e-05 0.0583134 -0.107061" mass="1.14898"
                    fullinertia="0.0154168 0.0147117 0.0012658 9.95417e-07 3.38147e-06 0.00213719"/>
          <!-- bbox min -0.081 0.04 -0.285, max 0.036 0.19 0.036 -->
          <geom type="cylinder" size="0.036 0.075" pos="0 0.115 0" quat="0.7071068 0.7071068 0 0" material="joint"/>
          <geom type="box" size="0.048 0.07 0.115" pos="-0.025 0.115 -0.135" material="white"/>
          <geom type="box" size="0.035 0.055 0.05" pos="-0.045 0.115 -0.235" material="white"/>
          <body name="LARM_JOINT2_Link" pos="0 0.095 -0.25">
            <joint name="LARM_JOINT2" type="hinge" axis="0 1 0" limited="true"
                   range="-2.75762 0" damping="0.2" armature="0.01"/>
            <inertial pos="-2.254e-05 0.00167107 -0.0715116" mass="0.577518"
                      fullinertia="0.00143966 0.00141763 0.0001972 -3e-07 1.2e-06 -7.596e-05"/>
            <!-- bbox min -0.069 -0.041 -0.153, max 0.035 0.084 0.035 -->
            <geom type="cylinder" size="0.035 0.0625" pos="0 0.0215 0" quat="0.7071068 0.7071068 0 0" material="joint"/>
            <geom type="box" size="0.045 0.042 0.07" pos="-0.022 0.021 -0.083" material="white"/>
            <body name="LARM_JOINT3_Link" pos="-0.03 0 0">
              <joint name="LARM_JOINT3" type="hinge" axis="0 0 1" limited="true"
                     range="-1.8326 2.87979" damping="0.2" armature="0.01"/>
              <inertial pos="-1.788e-05 -0.00395812 -0.20273" mass="0.457418"
                        fullinertia="0.00069205 0.00068903 0.00013509 3e-08 5.2e-07 -1.915e-05"/>
              <!-- bbox min -0.036 -0.036 -0.258, max 0.036 0.063 -0.14 -->
              <geom type="cylinder" size="0.036 0.059" pos="0 0 -0.199" material="shell"/>
              <geom type="box" size="0.028 0.02 0.05" pos="0 0.043 -0.2" material="shell"/>
              <body name="LARM_JOINT4_Link" pos="0 0 -0.235">
                <joint name="LARM_JOINT4" type="hinge" axis="0 1 0" limited="true"
                       range="-1.74533 1.74533" damping="0.2" armature="0.01"/>
                <inertial pos="0.00243131 0.00379733 -0.0577036" mass="0.418434"
                          fullinertia="0.00052016 0.00050569 0.00014004 1.69e-06 7.9e-06 -5.377e-05"/>
                <!-- bbox min -0.041 -0.026 -0.116, max 0.033 0.071 0.024 -->
                <geom type="cylinder" size="0.03 0.0485" pos="0 0.0225 0" quat="0.7071068 0.7071068 0 0" material="joint"/>
                <geom type="box" size="0.035 0.033 0.045" pos="-0.005 0.007 -0.068" material="white"/>
                <body name="LARM_JOINT5_Link" pos="-0.047 0 -0.09">
                  <joint name="LARM_JOINT5" type="hinge" axis="1 0 0" limited="true"
                         range="-2.84489 2.84489" damping="0.2" armature="0.01"/>
                  <inertial pos="-0.048476 -3.2e-06 -0.0388988" mass="1.05156"
                            fullinertia="0.00194072 0.00209392 0.00035788 1.1e-07 -0.00042482 1.2e-07"/>
                  <!-- bbox min -0.199 -0.055 -0.094, max 0.038 0.055 0.035 -->
                  <geom type="cylinder" size="0.022" fromto="0 0 0 0.038 0 0" material="joint"/>
                  <body name="LARM_hand" pos="0 0 0">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                    <!-- ToolChanger x -0.065..0, ChuckHand x -0.199..-0.065, y +-0.055, z -0.053..0.035 -->
                    <geom mass="0" name="LARM_tool_changer" type="box" size="0.0325 0.0335 0.045" pos="-0.0325 -0.0035 -0.015" material="joint"/>
                    <geom mass="0" name="LARM_palm" type="box" size="0.0475 0.055 0.044" pos="-0.1125 0 -0.009" material="white"/>
                    <geom mass="0" name="LARM_finger_a" type="box" size="0.0195 0.008 0.022" pos="-0.1795 0.035 -0.009" material="dark"/>
                    <geom mass="0" name="LARM_finger_b" type="box" size="0.0195 0.008 0.022" pos="-0.1795 -0.035 -0.009" material="dark"/>
                    <geom mass="0" class="visual" type="cylinder" size="0.014 0.012" pos="-0.07 0 -0.078" material="lens"/>
                    <site name="tool_l" pos="-0.199 0 0" quat="0.7071068 0 -0.7071068 0"/>
                    <site name="wrist_ft_l" pos="0 0 0" quat="0.7071068 0 -0.7071068 0"/>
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

  <!-- Joint PD: MuJoCo 2.2.2 <position> has no kv, so gainprm = kp, biasprm = 0 -kp -kv.
       forcerange = URDF effort (placeholders per the facts). Gains are starting points; accurate
       tracking under gravity needs gravity compensation (qfrc_applied). -->
  <actuator>
    <general name="CHEST_JOINT0" class="pd" joint="CHEST_JOINT0" ctrlrange="-2.84489 2.84489"
             forcerange="-100 100" gainprm="2000" biasprm="0 -2000 -100"/>
    <general name="HEAD_JOINT0" class="pd" joint="HEAD_JOINT0" ctrlrange="-1.22173 1.22173"
             forcerange="-100 100" gainprm="20" biasprm="0 -20 -1"/>
    <general name="HEAD_JOINT1" class="pd" joint="HEAD_JOINT1" ctrlrange="-0.349066 1.22173"
             forcerange="-100 100" gainprm="20" biasprm="0 -20 -1"/>
    <general name="RARM_JOINT0" class="pd" joint="RARM_JOINT0" ctrlrange="-1.53589 1.53589"
             forcerange="-150 150" gainprm="400" biasprm="0 -400 -20"/>
    <general name="RARM_JOINT1" class="pd" joint="RARM_JOINT1" ctrlrange="-2.44346 1.0472"
             forcerange="-200 200" gainprm="400" biasprm="0 -400 -20"/>
    <general name="RARM_JOINT2" class="pd" joint="RARM_JOINT2" ctrlrange="-2.75762 0"
             forcerange="-100 100" gainprm="200" biasprm="0 -200 -10"/>
    <general name="RARM_JOINT3" class="pd" joint="RARM_JOINT3" ctrlrange="-2.87979 1.8326"
             forcerange="-100 100" gainprm="100" biasprm="0 -100 -4"/>
    <general name="RARM_JOINT4" class="pd" joint="RARM_JOINT4" ctrlrange="-1.74533 1.74533"
             forcerange="-100 100" gainprm="100" biasprm="0 -100 -4"/>
    <general name="RARM_JOINT5" class="pd" joint="RARM_JOINT5" ctrlrange="-2.84489 2.84489"
             forcerange="-100 100" gainprm="50" biasprm="0 -50 -2"/>
    <general name="LARM_JOINT0" class="pd" joint="LARM_JOINT0" ctrlrange="-1.53589 1.53589"
             forcerange="-150 150" gainprm="400" biasprm="0 -400 -20"/>
    <general name="LARM_JOINT1" class="pd" joint="LARM_JOINT1" ctrlrange="-2.44346 1.0472"
             forcerange="-200 200" gainprm="400" biasprm="0 -400 -20"/>
    <general name="LARM_JOINT2" class="pd" joint="LARM_JOINT2" ctrlrange="-2.75762 0"
             forcerange="-100 100" gainprm="200" biasprm="0 -200 -10"/>
    <general name="LARM_JOINT3" class="pd" joint="LARM_JOINT3" ctrlrange="-1.8326 2.87979"
             forcerange="-100 100" gainprm="100" biasprm="0 -100 -4"/>
    <general name="LARM_JOINT4" class="pd" joint="LARM_JOINT4" ctrlrange="-1.74533 1.74533"
             forcerange="-100 100" gainprm="100" biasprm="0 -100 -4"/>
    <general name="LARM_JOINT5" class="pd" joint="LARM_JOINT5" ctrlrange="-2.84489 2.84489"
             forcerange="-100 100" gainprm="50" biasprm="0 -50 -2"/>
  </actuator>

  <sensor>
    <force name="wrist_force" site="wrist_ft"/>
    <torque name="wrist_torque" site="wrist_ft"/>
    <force name="wrist_force_l" site="wrist_ft_l"/>
    <torque name="wrist_torque_l" site="wrist_ft_l"/>
  </sensor>

</mujoco>
