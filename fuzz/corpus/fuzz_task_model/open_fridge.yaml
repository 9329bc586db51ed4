# Open a fridge door by 60 degrees (paper section 4.3: door-open, OR-RV).
# Coordinates are the scene frame's: the scene file's world coordinates, with the scene's `work`
# site at the origin (the door handle). The executor places the scene so that `work` sits at the
# robot's workspace point; the robot stands near the origin facing +x. Provisional numbers: the
# executor's engineer may adjust them to the scene.
#
# The hinge is 0.45 m to the left (+y) of the handle and 0.05 m behind it; the door swings toward
# the robot (-x) when it opens. With the handle at r = handle - hinge = (-0.05, -0.45, 0), a
# rotation about -z moves it along (-z) x r = (-0.45, 0.05, 0), toward -x: opening is a positive
# rotation about [0, 0, -1] (right-hand rule).
name: open_fridge
description: grasp the fridge door handle, swing the door open by 60 degrees, let go
scene: ../../models/scenes/fridge.xml
tasks:
  - skill: grasp
    object: door
    approach_direction: [1, 0, 0]
    object_upright_direction: [0, 0, 1]
    end_position: [0, 0, 0]              # the handle
  - skill: door-open                     # OR-RV
    rotation_axis: [0, 0, -1]
    rotation_center_position: [0.05, 0.45, 0]
    rotation_radius: 0.45                # the handle is 0.453 m from the hinge axis
    goal_angle_deg: 60
    start_position: inherit
  - skill: release
