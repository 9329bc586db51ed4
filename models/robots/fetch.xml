<!--
  Fetch mobile manipulator, MJCF for MuJoCo 2.2.2.

  Kinematics, limits, damping, masses and inertias: fetch_description/robots/fetch.urdf
  (ZebraDevs/fetch_ros 9c38de6), as collected in data/robots/fetch_kinematics.yaml.
  Geometry: primitive geoms sized from the collision-mesh bounding boxes of that file (the meshes
  are CC BY-NC-SA and are not used). Body frames equal the URDF link frames, so every joint origin
  is a body pos and every joint axis is the URDF axis.

  Deviations from the URDF, all deliberate:
  - The base is fixed to the world (fixed during manipulation, as in the paper); the wheels are
    unactuated hinges kept for completeness.
  - The cosmetic bellows joint/links are dropped (a static box in torso_fixed_link stands in).
  - The finger inertia of the URDF is degenerate (ixx 0.002, iyy = izz = 0); it is replaced by the
    inertia of a solid box of the pad's bounding box (mass unchanged, 0.0798 kg).
  - rpy of -6.1e-17 (numerical noise) on torso joints is treated as 0.
  - The two fingers are coupled by an equality (the real robot drives both with one command).

  Sites: "tool" at gripper_link's origin (the grasp centre), oriented by the project's tool-frame
  convention (z = approach direction = gripper_link x, y = finger axis = gripper_link y);
  "wrist_ft" at the wrist_roll_link / gripper_link mount (force/torque sensors below).
  Robot geoms use contype 1 / conaffinity 0: they touch the floor and scene objects, not each other.
-->
<mujoco model="fetch">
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
    <material name="shell" rgba="0.86 0.87 0.88 1"/>
    <material name="white" rgba="0.95 0.95 0.95 1"/>
    <material name="joint" rgba="0.36 0.38 0.42 1"/>
    <material name="dark" rgba="0.16 0.17 0.19 1"/>
    <material name="blue" rgba="0.23 0.42 0.68 1"/>
    <material name="lens" rgba="0.05 0.05 0.06 1"/>
    <material name="red" rgba="0.8 0.1 0.1 1"/>
  </asset>

  <default>
    <geom contype="1" conaffinity="0" material="shell"/>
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

    <body name="base_link" pos="0 0 0">
      <inertial pos="-0.0036 0.0 0.0014" mass="70.1294"
                fullinertia="1.225 1.2853 0.987 0.0099 0.0062 -0.0034"/>
      <!-- bbox x -0.2869..0.2864, y +-0.2641, z 0..0.3589: a round base, dark skirt, light top -->
      <geom name="base_skirt" type="cylinder" size="0.264 0.04" pos="0 0 0.045" material="dark"/>
      <geom name="base_body" type="cylinder" size="0.266 0.135" pos="0 0 0.2239" material="white"/>
      <geom name="base_bumper" class="visual" type="box" size="0.03 0.16 0.02" pos="0.255 0 0.11"
            material="dark"/>
      <geom name="laser_window" class="visual" type="box" size="0.02 0.12 0.014" pos="0.252 0 0.255"
            material="lens"/>
      <geom name="estop" class="visual" type="cylinder" size="0.018 0.012" pos="-0.12465 0.25 0.32"
            quat="0.7071068 0.7071068 0 0" material="red"/>
      <site name="laser" pos="0.235 0 0.2878" quat="0 1 0 0"/>

      <body name="r_wheel_link" pos="0.0012914 -0.18738 0.055325">
        <joint name="r_wheel_joint" type="hinge" axis="0 1 0" limited="false" damping="1"/>
        <inertial pos="0 0 0" mass="4.3542" diaginertia="0.0045 0.005 0.0045"/>
        <geom class="visual" type="cylinder" size="0.0603 0.0448" quat="0.7071068 0.7071068 0 0"
              material="dark"/>
      </body>
      <body name="l_wheel_link" pos="0.0012914 0.18738 0.055325">
        <joint name="l_wheel_joint" type="hinge" axis="0 1 0" limited="false" damping="1"/>
        <inertial pos="0 0 0" mass="4.3542" diaginertia="0.0045 0.005 0.0045"/>
        <geom class="visual" type="cylinder" size="0.0603 0.0448" quat="0.7071068 0.7071068 0 0"
              material="dark"/>
      </body>

      <body name="torso_fixed_link" pos="-0.086875 0 0.377425">
        <inertial pos="-0.0722 0.0057 0.2656" mass="13.2775"
                  fullinertia="0.3861 0.3388 0.1018 0.0015 -0.0102 0.0117"/>
        <!-- bbox x -0.1683..-0.0321, y +-0.1553, z -0.0186..0.4433 -->
        <geom name="torso_fixed" type="box" size="0.0681 0.1553 0.23095" pos="-0.1002 0 0.21235"
              material="white"/>
        <!-- stands in for the cosmetic bellows (bbox x -0.0332..0.0431, y +-0.1494) -->
        <geom name="bellows" class="visual" type="box" size="0.038 0.14 0.2" pos="0.005 0 0.22"
              material="dark"/>
      </body>

      <body name="torso_lift_link" pos="-0.086875 0 0.37743">
        <joint name="torso_lift_joint" type="slide" axis="0 0 1" limited="true" range="0 0.38615"
               damping="100.0"/>
        <inertial pos="-0.0013 -0.0009 0.2935" mass="10.7796"
                  fullinertia="0.3354 0.3354 0.0954 0.0 -0.0162 -0.0006"/>
        <!-- bbox x -0.1852..0.1716, y +-0.1708, z 0.0285..0.6030 -->
        <geom name="torso_column" type="box" size="0.085 0.125 0.27" pos="-0.095 0 0.3"
              material="shell"/>
        <geom name="torso_top" type="box" size="0.1225 0.1708 0.02" pos="-0.0625 0 0.583"
              material="white"/>
        <geom name="shoulder_mount" type="box" size="0.0875 0.06 0.02" pos="0.0841 0 0.2805"
              material="joint"/>

        <body name="head_pan_link" pos="0.053125 0 0.603001417713939">
          <joint name="head_pan_joint" type="hinge" axis="0 0 1" limited="true" range="-1.57 1.57"/>
          <inertial pos="0.0321 0.0161 0.0390" mass="2.2556"
                    fullinertia="0.0129 0.0095 0.0184 0.0002 0.0007 -0.0"/>
          <!-- bbox x -0.1249..0.1975, y +-0.143, z -0.003..0.113: the shell behind the tilt head -->
          <geom name="head_neck" type="cylinder" size="0.07 0.01" pos="0 0 0.007" material="joint"/>
          <geom name="head_shell" type="box" size="0.1 0.143 0.055" pos="-0.025 0 0.058"
                material="white"/>
          <body name="head_tilt_link" pos="0.14253 0 0.057999">
            <joint name="head_tilt_joint" type="hinge" axis="0 1 0" limited="true"
                   range="-0.76 1.45"/>
            <inertial pos="0.0081 0.0025 0.0113" mass="0.9087"
                      fullinertia="0.0061 0.0014 0.0061 -0.0 0.0002 -0.0001"/>
            <!-- bbox +-0.055, +-0.105, +-0.055 -->
            <geom name="head_face" type="box" size="0.055 0.105 0.055" material="white"/>
            <geom name="head_visor" class="visual" type="box" size="0.003 0.09 0.03"
                  pos="0.055 0 0.018" material="dark"/>
            <geom name="head_rgb" class="visual" type="cylinder" size="0.011 0.003"
                  pos="0.059 0.02 0.0225" quat="0.7071068 0 0.7071068 0" material="lens"/>
            <geom name="head_depth" class="visual" type="cylinder" size="0.011 0.003"
                  pos="0.059 0.045 0.0225" quat="0.7071068 0 0.7071068 0" material="lens"/>
            <geom name="head_ir" class="visual" type="cylinder" size="0.011 0.003"
                  pos="0.059 -0.035 0.0225" quat="0.7071068 0 0.7071068 0" material="lens"/>
            <site name="head_camera" pos="0.055 0 0.0225"/>
          </body>
        </body>

        <body name="shoulder_pan_link" pos="0.119525 0 0.34858">
          <joint name="shoulder_pan_joint" type="hinge" axis="0 0 1" limited="true"
                 range="-1.6056 1.6056" damping="1.0"/>
          <inertial pos="0.0927 -0.0056 0.0564" mass="2.5587"
                    fullinertia="0.0043 0.0087 0.0087 -0.0001 0.001 -0.0001"/>
          <!-- bbox x -0.052..0.1775, y -0.0745..0.052, z -0.048..0.1205 -->
          <geom name="shoulder_pan_hub" type="cylinder" size="0.052 0.045" pos="0 0 -0.003"
                material="joint"/>
          <geom name="shoulder_pan_arm" type="capsule" size="0.048" fromto="0 0 0.03 0.09 0 0.06"/>
          <body name="shoulder_lift_link" pos="0.117 0 0.0599999999999999">
            <joint name="shoulder_lift_joint" type="hinge" axis="0 1 0" limited="true"
                   range="-1.221 1.518" damping="1.0"/>
            <inertial pos="0.1432 0.0072 -0.0001" mass="2.6615"
                      fullinertia="0.0028 0.0111 0.0112 -0.0021 -0.0 -0.0"/>
            <!-- bbox x -0.06..0.172, y -0.052..0.0705, z +-0.0597 -->
            <geom name="shoulder_lift_hub" type="cylinder" size="0.0597 0.06125"
                  pos="0 0.00925 0" quat="0.7071068 0.7071068 0 0" material="joint"/>
            <geom name="shoulder_lift_arm" type="cylinder" size="0.05" fromto="0.03 0 0 0.172 0 0"/>
            <body name="upperarm_roll_link" pos="0.219 0 0">
              <joint name="upperarm_roll_joint" type="hinge" axis="1 0 0" limited="false"
                     damping="5.0"/>
              <inertial pos="0.1165 0.0014 0.0000" mass="2.3311"
                        fullinertia="0.0019 0.0045 0.0047 -0.0001 0.0 0.0"/>
              <!-- bbox x -0.048..0.185, y -0.0705..0.052, z +-0.052 -->
              <geom name="upperarm_roll_ring" type="cylinder" size="0.052 0.01"
                    fromto="-0.047 0 0 -0.027 0 0" material="blue"/>
              <geom name="upperarm" type="cylinder" size="0.05" fromto="-0.027 0 0 0.1 0 0"/>
              <geom name="elbow_hub_outer" type="cylinder" size="0.052 0.06125"
                    pos="0.133 -0.00925 0" quat="0.7071068 0.7071068 0 0" material="joint"/>
              <body name="elbow_flex_link" pos="0.133 0 0">
                <joint name="elbow_flex_joint" type="hinge" axis="0 1 0" limited="true"
                       range="-2.251 2.251" damping="1.0"/>
                <inertial pos="0.1279 0.0073 0.0000" mass="2.1299"
                          fullinertia="0.0024 0.0082 0.0084 -0.0016 0.0 -0.0"/>
                <!-- bbox x -0.052..0.166, y -0.052..0.0705, z +-0.052 -->
                <geom name="elbow_hub_inner" type="cylinder" size="0.05 0.0625"
                      pos="0 0.0085 0" quat="0.7071068 0.7071068 0 0" material="joint"/>
                <geom name="elbow_arm" type="cylinder" size="0.048" fromto="0.03 0 0 0.166 0 0"/>
                <body name="forearm_roll_link" pos="0.197 0 0">
                  <joint name="forearm_roll_joint" type="hinge" axis="1 0 0" limited="false"
                         damping="5.0"/>
                  <inertial pos="0.1097 -0.0266 0.0000" mass="1.6563"
                            fullinertia="0.0016 0.003 0.0035 -0.0003 0.0 -0.0"/>
                  <!-- bbox x -0.032..0.1765, y -0.087..0.052, z +-0.052 -->
                  <geom name="forearm_roll_ring" type="cylinder" size="0.048 0.01"
                        fromto="-0.031 0 0 -0.011 0 0" material="blue"/>
                  <geom name="forearm" type="cylinder" size="0.045" fromto="-0.011 0 0 0.1 0 0"/>
                  <geom name="wrist_hub_outer" type="cylinder" size="0.052 0.0695"
                        pos="0.1245 -0.0175 0" quat="0.7071068 0.7071068 0 0" material="joint"/>
                  <body name="wrist_flex_link" pos="0.1245 0 0">
                    <joint name="wrist_flex_joint" type="hinge" axis="0 1 0" limited="true"
                           range="-2.16 2.16" damping="1.0"/>
                    <inertial pos="0.0882 0.0009 -0.0001" mass="1.725"
                              fullinertia="0.0018 0.0042 0.0042 -0.0001 -0.0 0.0"/>
                    <!-- bbox x -0.052..0.1165, y -0.054..0.067, z +-0.052 -->
                    <geom name="wrist_hub_inner" type="cylinder" size="0.048 0.0605"
                          pos="0 0.0065 0" quat="0.7071068 0.7071068 0 0" material="joint"/>
                    <geom name="wrist" type="cylinder" size="0.045" fromto="0.03 0 0 0.1165 0 0"/>
                    <body name="wrist_roll_link" pos="0.1385 0 0">
                      <joint name="wrist_roll_joint" type="hinge" axis="1 0 0" limited="false"
                             damping="5.0"/>
                      <inertial pos="0.0095 0.0004 -0.0002" mass="0.1354"
                                diaginertia="0.0001 0.0001 0.0001"/>
                      <!-- bbox x -0.023..0.0195, y +-0.0519, z +-0.052 -->
                      <geom name="wrist_roll" type="cylinder" size="0.05" fromto="-0.022 0 0 0.0195 0 0"
                            material="blue"/>
                      <body name="gripper_link" pos="0.16645 0 0">
                        <inertial pos="-0.0900 -0.0001 -0.0017" mass="1.5175"
                                  fullinertia="0.0013 0.0019 0.0024 -0.0 0.0 -0.0"/>
                        <!-- palm bbox x -0.154..-0.032, y +-0.063, z -0.0399..0.0396 -->
                        <geom name="gripper_palm" type="box" size="0.061 0.063 0.03975"
                              pos="-0.093 0 -0.00015" material="dark"/>
                        <geom name="gripper_rail" class="visual" type="box" size="0.004 0.055 0.012"
                              pos="-0.0305 0 0" material="joint"/>
                        <site name="tool" pos="0 0 0" quat="0.7071068 0 0.7071068 0"/>
                        <site name="wrist_ft" pos="-0.14695 0 0" quat="0.7071068 0 0.7071068 0"/>
                        <body name="r_gripper_finger_link" pos="0 0.015425 0">
                          <joint name="r_gripper_finger_joint" type="slide" axis="0 1 0"
                                 limited="true" range="0.0 0.05" damping="100.0"/>
                          <!-- URDF inertia is degenerate; solid box of the pad bbox instead -->
                          <inertial pos="-0.01 0 0" mass="0.0798"
                                    diaginertia="6.0e-6 2.85e-5 2.53e-5"/>
                          <!-- bbox x -0.029..0.031, y -0.0157..-0.0014, z +-0.0132 -->
                          <geom name="r_finger" type="box" size="0.03 0.00715 0.0132"
                                pos="0.001 -0.00855 0" material="joint"/>
                        </body>
                        <body name="l_gripper_finger_link" pos="0 -0.015425 0">
                          <joint name="l_gripper_finger_joint" type="slide" axis="0 -1 0"
                                 limited="true" range="0.0 0.05" damping="100.0"/>
                          <inertial pos="-0.01 0 0" mass="0.0798"
                                    diaginertia="6.0e-6 2.85e-5 2.53e-5"/>
                          <!-- bbox x -0.029..0.031, y 0.0014..0.0157, z +-0.0132 -->
                          <geom name="l_finger" type="box" size="0.03 0.00715 0.0132"
                                pos="0.001 0.00855 0" material="joint"/>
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

  <equality>
    <!-- one gripper command drives both fingers (gripper_keyboard.py: total gap 0..0.1) -->
    <joint name="finger_coupling" joint1="l_gripper_finger_joint" joint2="r_gripper_finger_joint"
           polycoef="0 1 0 0 0"/>
  </equality>

  <!-- Joint PD: MuJoCo 2.2.2 <position> has no kv, so gainprm = kp, biasprm = 0 -kp -kv.
       forcerange = URDF effort. Gains are starting points; the arm needs gravity compensation
       (qfrc_applied) for accurate tracking under gravity. -->
  <actuator>
    <general name="torso_lift_joint" class="pd" joint="torso_lift_joint" ctrlrange="0 0.38615"
             forcerange="-450 450" gainprm="20000" biasprm="0 -20000 -3000"/>
    <general name="shoulder_pan_joint" class="pd" joint="shoulder_pan_joint"
             ctrlrange="-1.6056 1.6056" forcerange="-33.82 33.82" gainprm="1000"
             biasprm="0 -1000 -60"/>
    <general name="shoulder_lift_joint" class="pd" joint="shoulder_lift_joint"
             ctrlrange="-1.221 1.518" forcerange="-131.76 131.76" gainprm="2000"
             biasprm="0 -2000 -100"/>
    <general name="upperarm_roll_joint" class="pd" joint="upperarm_roll_joint" ctrllimited="false"
             forcerange="-76.94 76.94" gainprm="600" biasprm="0 -600 -20"/>
    <general name="elbow_flex_joint" class="pd" joint="elbow_flex_joint" ctrlrange="-2.251 2.251"
             forcerange="-66.18 66.18" gainprm="1000" biasprm="0 -1000 -40"/>
    <general name="forearm_roll_joint" class="pd" joint="forearm_roll_joint" ctrllimited="false"
             forcerange="-29.35 29.35" gainprm="300" biasprm="0 -300 -8"/>
    <general name="wrist_flex_joint" class="pd" joint="wrist_flex_joint" ctrlrange="-2.16 2.16"
             forcerange="-25.7 25.7" gainprm="300" biasprm="0 -300 -8"/>
    <general name="wrist_roll_joint" class="pd" joint="wrist_roll_joint" ctrllimited="false"
             forcerange="-7.36 7.36" gainprm="100" biasprm="0 -100 -2"/>
    <general name="gripper" class="pd" joint="r_gripper_finger_joint" ctrlrange="0 0.05"
             forcerange="-60 60" gainprm="2000" biasprm="0 -2000 -50"/>
    <general name="head_pan_joint" class="pd" joint="head_pan_joint" ctrlrange="-1.57 1.57"
             forcerange="-0.32 0.32" gainprm="5" biasprm="0 -5 -0.3"/>
    <general name="head_tilt_joint" class="pd" joint="head_tilt_joint" ctrlrange="-0.76 1.45"
             forcerange="-0.68 0.68" gainprm="10" biasprm="0 -10 -0.5"/>
  </actuator>

  <sensor>
    <force name="wrist_force" site="wrist_ft"/>
    <torque name="wrist_torque" site="wrist_ft"/>
  </sensor>

</mujoco>
