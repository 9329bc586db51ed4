<!--
  Fridge with a hinged door: the RV-RV (door) scene of the skill executor (paper section 3).
  MJCF for MuJoCo 2.2.2, included by the executor beside a robot (models/robots/*.xml) and a hand.

  Include contract (same for every file in models/scenes/, see docs/scenes.md):
  - Only <asset>, <worldbody> and <contact> here: <compiler>, <option>, <size>, <visual>,
    <default> and <keyframe> come from the robot file. ANGLES ARE RADIANS: the robot's
    <compiler angle="radian"/> governs the merged model, so the hinge range below is in rad.
    (Loaded on its own, MuJoCo's default is degrees and the range would read as 1.75 deg: load
    it under a radian compiler, as tests/executor/scene_test.cc does, for anything but parsing.)
  - Everything hangs under the static root body "scene" (no joint), whose body_pos/body_quat the
    executor writes after loading; its frame is the scene frame of the task parameters:
    front toward -x (the robot stands at -x looking +x), z up.
  - Site "work" in "scene" at (0,0,0): the centre of the closed door's handle.
  - Fixture geoms the hand or a grasped object may touch: contype 2 / conaffinity 2, condim 3
    (robot links are contype 1 / conaffinity 0 and never touch them). Visual-only geoms: 0 / 0.
  - Every geom names its material (the robot files' <default> would otherwise paint it).

  Geometry (scene frame, m): cabinet box x 0.072..0.672, y -0.15..0.45, z -0.55..0.45.
  Door "door": plate x 0.05..0.07 (20 mm), y -0.15..0.45, z -0.545..0.445, 3 kg with a vertical
  bar handle standing 0.05 m in front of it (its centre at (0,0,0) when closed). Hinge
  "door_hinge" on the door's left edge seen from the robot (+y side), axis through
  (0.05, 0.45, z) = the door body's origin, in the plate's front plane. The axis is -z so that
  POSITIVE qpos OPENS: the handle swings toward the robot (-x) and slightly +y; range 0..1.75 rad,
  0 = closed (the limit is the stop). Radius hinge axis -> handle centre =
  hypot(0.45, 0.05) = 0.4528 m (lever arm 0.45 m normal to the closed plate). At 1 rad the
  handle centre is at hinge + Rz(-1) (-0.05, -0.45) = (-0.3557, 0.2489, 0).
  Sites: "handle" on the door at the handle centre, "hinge" on "scene" on the axis at the
  handle's height (0.05, 0.45, 0). Door inertia: composite of plate 2.8 kg, bar 0.15 kg and two
  posts 0.025 kg, computed by MuJoCo and written out. Door-cabinet contacts are excluded (2 mm
  gap; the hinge guides the door).
-->
<mujoco model="fridge">
  <asset>
    <material name="fridge_body" rgba="0.90 0.91 0.92 1" specular="0.3"/>
    <material name="fridge_door" rgba="0.94 0.95 0.96 1" specular="0.3"/>
    <material name="fridge_metal" rgba="0.70 0.71 0.73 1" specular="0.8" shininess="0.6"/>
    <material name="fridge_dark" rgba="0.18 0.18 0.20 1"/>
  </asset>

  <worldbody>
    <body name="scene">
      <site name="work" pos="0 0 0" size="0.008" rgba="1 0.3 0.1 0.6"/>
      <site name="hinge" pos="0.05 0.45 0" size="0.008" rgba="0.2 0.3 1 0.6"/>
      <geom name="fridge_cabinet" type="box" size="0.3 0.3 0.5" pos="0.372 0.15 -0.05"
            material="fridge_body" contype="2" conaffinity="2" condim="3"/>
      <!-- visual: kick plate and the two hinge pins on the axis -->
      <geom name="fridge_kick" type="box" size="0.003 0.29 0.03" pos="0.069 0.15 -0.52"
            material="fridge_dark" contype="0" conaffinity="0"/>
      <geom name="fridge_pin_top" type="cylinder" size="0.008 0.01" pos="0.05 0.45 0.455"
            material="fridge_metal" contype="0" conaffinity="0"/>
      <geom name="fridge_pin_bottom" type="cylinder" size="0.008 0.01" pos="0.05 0.45 -0.555"
            material="fridge_metal" contype="0" conaffinity="0"/>

      <body name="door" pos="0.05 0.45 0">
        <joint name="door_hinge" type="hinge" pos="0 0 0" axis="0 0 -1" limited="true"
               range="0 1.75" damping="1"/>
        <inertial pos="0.0064167 -0.31 -0.046667" mass="3"
                  fullinertia="0.3193 0.2318 0.08888 -0.001505 0.0005017 0.0014"/>
        <site name="handle" pos="-0.05 -0.45 0" size="0.008" rgba="0.1 0.8 0.2 0.6"/>
        <geom name="door_plate" type="box" size="0.01 0.3 0.495" pos="0.01 -0.3 -0.05"
              material="fridge_door" contype="2" conaffinity="2" condim="3"/>
        <!-- vertical bar handle (radius 12 mm, 0.3 m) on two posts, 0.05 m off the plate -->
        <geom name="door_handle" type="capsule" fromto="-0.05 -0.45 -0.15 -0.05 -0.45 0.15"
              size="0.012" material="fridge_metal" contype="2" conaffinity="2" condim="3"/>
        <geom name="door_post_top" type="capsule" fromto="-0.05 -0.45 0.12 0 -0.45 0.12"
              size="0.008" material="fridge_metal" contype="2" conaffinity="2" condim="3"/>
        <geom name="door_post_bottom" type="capsule" fromto="-0.05 -0.45 -0.12 0 -0.45 -0.12"
              size="0.008" material="fridge_metal" contype="2" conaffinity="2" condim="3"/>
      </body>
    </body>
  </worldbody>

  <contact>
    <exclude name="fridge_exclude_door" body1="scene" body2="door"/>
  </contact>
</mujoco>
