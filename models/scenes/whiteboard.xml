<!--
  Whiteboard with a marked strip and an eraser on its ledge: the PC1-PC1 (wipe) scene of the skill
  executor (paper section 3). MJCF for MuJoCo 2.2.2, included by the executor beside a robot
  (models/robots/*.xml) and a hand.

  Include contract (same for every file in models/scenes/, see docs/scenes.md):
  - Only <asset> and <worldbody> here: <compiler>, <option>, <size>, <visual>, <default> and
    <keyframe> come from the robot file. The robot's <compiler angle="radian"/> governs the merged
    model, so any angle here would be in radians (this file has none; orientations are quats).
  - Everything hangs under the static root body "scene" (no joint), whose body_pos/body_quat the
    executor writes after loading; its frame is the scene frame of the task parameters:
    front toward -x (the robot stands at -x looking +x), z up.
  - Site "work" in "scene" at (0,0,0): the centre of the strip on the board face.
  - Fixture geoms the hand or a grasped object may touch: contype 2 / conaffinity 2, condim 3
    (robot links are contype 1 / conaffinity 0 and never touch them). Visual-only geoms: 0 / 0.
  - Every geom names its material (the robot files' <default> would otherwise paint it).

  Geometry (scene frame, m): board "board" x 0..0.02 (face at x = 0, facing -x), y -0.4..0.4,
  z -0.25..0.25. Geom "strip": visual-only box on the face, half-sizes (0.0005, 0.15, 0.03):
  y -0.15..0.15, z -0.03..0.03 (the executor reads geom_size[1], [2] for coverage).
  Ledge "ledge": top surface at z = -0.28, x -0.12..0.02, 20 mm thick; a back plate closes the
  board face down to it. Eraser "eraser" (0.1 kg): a 0.05 x 0.05 x 0.06 m block plus a 10 mm felt
  pad "pad" on its +x face, x -0.065..-0.005 (5 mm in front of the face), y +-0.025,
  z -0.28..-0.22, standing on the ledge with the pad toward the board. Its 0.06 m height equals the
  strip's, so one stroke along y covers the strip. Site "grasp" at the centre of the eraser's -x
  half, (-0.05, 0, -0.25): where the hand holds it, pad toward +x.
  The eraser is free, but MuJoCo allows a free joint only on a top-level body, and the eraser must
  move with "scene": so its six DoF are three slides along the scene axes "eraser_x", "eraser_y",
  "eraser_z" and a ball joint "eraser_rot" (qpos: x y z in the scene frame, then a quaternion);
  read its pose from body "eraser" (xpos/xquat) or site "grasp".
  Friction: pad 0.4 and board 0.3 (MuJoCo takes the larger: pad on board 0.4, felt on melamine);
  block and ledge keep 1.
-->
<mujoco model="whiteboard">
  <asset>
    <material name="whiteboard_face" rgba="0.97 0.97 0.96 1" specular="0.5" shininess="0.5"/>
    <material name="whiteboard_frame" rgba="0.70 0.72 0.75 1" specular="0.6"/>
    <material name="whiteboard_ink" rgba="0.12 0.25 0.75 1"/>
    <material name="whiteboard_eraser" rgba="0.20 0.22 0.26 1"/>
    <material name="whiteboard_felt" rgba="0.45 0.45 0.47 1"/>
  </asset>

  <worldbody>
    <body name="scene">
      <site name="work" pos="0 0 0" size="0.008" rgba="1 0.3 0.1 0.6"/>
      <geom name="board" type="box" size="0.01 0.4 0.25" pos="0.01 0 0" friction="0.3 0.005 0.0001"
            material="whiteboard_face" contype="2" conaffinity="2" condim="3"/>
      <geom name="strip" type="box" size="0.0005 0.15 0.03" pos="-0.0005 0 0"
            material="whiteboard_ink" contype="0" conaffinity="0"/>
      <!-- visual aluminium frame around the board, behind the face plane's front by 2 mm -->
      <geom name="whiteboard_frame_top" type="box" size="0.012 0.415 0.0075" pos="0.01 0 0.2575"
            material="whiteboard_frame" contype="0" conaffinity="0"/>
      <geom name="whiteboard_frame_left" type="box" size="0.012 0.0075 0.25" pos="0.01 0.4075 0"
            material="whiteboard_frame" contype="0" conaffinity="0"/>
      <geom name="whiteboard_frame_right" type="box" size="0.012 0.0075 0.25" pos="0.01 -0.4075 0"
            material="whiteboard_frame" contype="0" conaffinity="0"/>
      <!-- back plate x 0..0.02 from the board's bottom edge down to the ledge -->
      <geom name="whiteboard_back" type="box" size="0.01 0.4 0.015" pos="0.01 0 -0.265"
            material="whiteboard_frame" contype="2" conaffinity="2" condim="3"/>
      <geom name="ledge" type="box" size="0.07 0.415 0.01" pos="-0.05 0 -0.29"
            material="whiteboard_frame" contype="2" conaffinity="2" condim="3"/>

      <body name="eraser" pos="-0.035 0 -0.25">
        <joint name="eraser_x" type="slide" axis="1 0 0"/>
        <joint name="eraser_y" type="slide" axis="0 1 0"/>
        <joint name="eraser_z" type="slide" axis="0 0 1"/>
        <joint name="eraser_rot" type="ball"/>
        <inertial pos="-0.002 0 0" mass="0.1" diaginertia="5.083e-05 5.693e-05 4.777e-05"/>
        <site name="grasp" pos="-0.015 0 0" size="0.006" rgba="0.1 0.8 0.2 0.6"/>
        <geom name="eraser_block" type="box" size="0.025 0.025 0.03" pos="-0.005 0 0"
              material="whiteboard_eraser" contype="2" conaffinity="2" condim="3"/>
        <geom name="pad" type="box" size="0.005 0.025 0.03" pos="0.025 0 0"
              friction="0.4 0.005 0.0001"
              material="whiteboard_felt" contype="2" conaffinity="2" condim="3"/>
      </body>
    </body>
  </worldbody>
</mujoco>
