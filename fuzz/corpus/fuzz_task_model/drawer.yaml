# Open a drawer and close it again (paper section 4.3: drawer-open, drawer-close).
# Coordinates are the scene frame's: the scene file's world coordinates, with the scene's `work`
# site at the origin (the drawer handle). The executor places the scene so that `work` sits at the
# robot's workspace point; the robot stands near the origin facing +x. Provisional numbers: the
# executor's engineer may adjust them to the scene.
name: drawer
description: grasp the drawer handle, pull the drawer open by 15 cm, push it closed, let go
scene: ../../models/scenes/cabinet.xml
tasks:
  - skill: grasp
    object: drawer
    approach_direction: [1, 0, 0]        # the hand reaches forward (+x) to the handle
    object_upright_direction: [0, 0, 1]
    end_position: [0, 0, 0]              # the handle
  - skill: drawer-open                   # OP-PR
    detach_direction: [-1, 0, 0]         # the drawer opens toward the robot
    start_position: inherit
    end_position: [-0.15, 0, 0]
  - skill: drawer-close                  # PR-OP
    attach_direction: [1, 0, 0]          # toward the closed stop
    start_position: inherit
    end_position: [0, 0, 0]
  - skill: release
