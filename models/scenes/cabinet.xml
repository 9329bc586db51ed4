<!--
  Cabinet with one drawer: the PR-PR (drawer) scene of the skill executor (paper section 3).
  MJCF for MuJoCo 2.2.2, included by the executor beside a robot (models/robots/*.xml) and a hand.

  Include contract (same for every file in models/scenes/, see docs/scenes.md):
  - Only <asset>, <worldbody> and <contact> here: <compiler>, <option>, <size>, <visual>,
    <default> and <keyframe> come from the robot file. The robot's <compiler angle="radian"/>
    governs the merged model, so every angle here is in radians (there are none in this file but
    the joint range, which is a length); loaded on its own the file still compiles.
  - Everything hangs under the static root body "scene" (no joint), whose body_pos/body_quat the
    executor writes after loading; its frame is the scene frame of the task parameters:
    front toward -x (the robot stands at -x looking +x), z up.
  - Site "work" in "scene" at (0,0,0): the centre of the closed drawer's handle.
  - Fixture geoms the hand or a grasped object may touch: contype 2 / conaffinity 2, condim 3
    (robot links are contype 1 / conaffinity 0 and never touch them). Visual-only geoms: 0 / 0.
  - Every geom names its material (the robot files' <default> would otherwise paint it).

  Geometry (scene frame, m): carcass of 15 mm plates x 0.04..0.44, y -0.25..0.25, z -0.15..0.15,
  open toward -x. Drawer "drawer" (2 kg; front plate, box, bar handle) slides along x on
  "drawer_slide", range -0.30..0: 0 = closed (the joint limit is the end stop; the drawer front
  is then flush with the carcass front at x = 0.04), negative = pulled open toward the robot.
  The bar handle stands 0.04 m off the front; its centre is the drawer body's origin, so at
  qpos 0 the drawer site "handle" coincides with "work". Gaps of 3 mm or more between drawer and
  carcass; their contacts are excluded anyway (the slide joint guides the drawer).
  Drawer inertia: the composite of its geoms (front 0.8 kg, bottom 0.45, sides 0.2 + 0.2,
  back 0.2, bar 0.1, posts 2 x 0.025), computed by MuJoCo and written out.
-->
<mujoco model="cabinet">
  <asset>
    <material name="cabinet_wood" rgba="0.72 0.56 0.38 1"/>
    <material name="cabinet_front" rgba="0.80 0.66 0.47 1"/>
    <material name="cabinet_metal" rgba="0.75 0.76 0.78 1" specular="0.8" shininess="0.6"/>
  </asset>

  <worldbody>
    <body name="scene">
      <site name="work" pos="0 0 0" size="0.008" rgba="1 0.3 0.1 0.6"/>
      <!-- carcass: 15 mm plates, interior x 0.04..0.425, y +-0.235, z +-0.135 -->
      <geom name="cabinet_top" type="box" size="0.2 0.25 0.0075" pos="0.24 0 0.1425"
            material="cabinet_wood" contype="2" conaffinity="2" condim="3"/>
      <geom name="cabinet_bottom" type="box" size="0.2 0.25 0.0075" pos="0.24 0 -0.1425"
            material="cabinet_wood" contype="2" conaffinity="2" condim="3"/>
      <geom name="cabinet_left" type="box" size="0.2 0.0075 0.135" pos="0.24 0.2425 0"
            material="cabinet_wood" contype="2" conaffinity="2" condim="3"/>
      <geom name="cabinet_right" type="box" size="0.2 0.0075 0.135" pos="0.24 -0.2425 0"
            material="cabinet_wood" contype="2" conaffinity="2" condim="3"/>
      <geom name="cabinet_back" type="box" size="0.0075 0.235 0.135" pos="0.4325 0 0"
            material="cabinet_wood" contype="2" conaffinity="2" condim="3"/>

      <body name="drawer" pos="0 0 0">
        <joint name="drawer_slide" type="slide" axis="1 0 0" limited="true" range="-0.30 0"
               damping="2" frictionloss="0.5"/>
        <inertial pos="0.15693 0 -0.03225" mass="2"
                  fullinertia="0.05603 0.04793 0.08168 0 0.00523 0"/>
        <site name="handle" pos="0 0 0" size="0.008" rgba="0.1 0.8 0.2 0.6"/>
        <!-- front plate x 0.04..0.058 in the opening (3 mm gaps) -->
        <geom name="drawer_front" type="box" size="0.009 0.232 0.132" pos="0.049 0 0"
              material="cabinet_front" contype="2" conaffinity="2" condim="3"/>
        <!-- box behind it: x 0.058..0.40, 10 mm plates, top open at z 0.08 -->
        <geom name="drawer_bottom" type="box" size="0.171 0.225 0.005" pos="0.229 0 -0.12"
              material="cabinet_wood" contype="2" conaffinity="2" condim="3"/>
        <geom name="drawer_left" type="box" size="0.171 0.005 0.0975" pos="0.229 0.22 -0.0175"
              material="cabinet_wood" contype="2" conaffinity="2" condim="3"/>
        <geom name="drawer_right" type="box" size="0.171 0.005 0.0975" pos="0.229 -0.22 -0.0175"
              material="cabinet_wood" contype="2" conaffinity="2" condim="3"/>
        <geom name="drawer_back" type="box" size="0.005 0.215 0.0975" pos="0.395 0 -0.0175"
              material="cabinet_wood" contype="2" conaffinity="2" condim="3"/>
        <!-- bar handle along y (radius 10 mm, 0.16 m) on two posts, 0.04 m off the front -->
        <geom name="drawer_handle" type="capsule" fromto="0 -0.08 0 0 0.08 0" size="0.01"
              material="cabinet_metal" contype="2" conaffinity="2" condim="3"/>
        <geom name="drawer_post_l" type="capsule" fromto="0 0.07 0 0.04 0.07 0" size="0.006"
              material="cabinet_metal" contype="2" conaffinity="2" condim="3"/>
        <geom name="drawer_post_r" type="capsule" fromto="0 -0.07 0 0.04 -0.07 0" size="0.006"
              material="cabinet_metal" contype="2" conaffinity="2" condim="3"/>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude name="cabinet_exclude_drawer" body1="scene" body2="drawer"/>
  </contact>
</mujoco>
