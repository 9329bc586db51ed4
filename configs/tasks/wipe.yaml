# Wipe a whiteboard with an eraser (paper section 4.3: place, wipe, pick).
# Coordinates are the scene frame's: the scene file's world coordinates, with the scene's `work`
# site at the origin (the centre of the marked strip on the board face, which lies in the plane
# x = 0 and faces -x, toward the robot). The executor places the scene so that `work` sits at the
# robot's workspace point; the robot stands near the origin facing +x. Provisional numbers: the
# executor's engineer may adjust them to the scene.
#
# Positions are those of the grasp point (the eraser's `grasp` site, which the hand holds); the
# eraser's pad face is 0.045 m in front of it (+x), so the pad touches the board (x = 0) when the
# grasp point is at x = -0.045.
name: wipe
description: take the eraser from the ledge, press it on the board, wipe 30 cm to the left, lift it off, let go
scene: ../../models/scenes/whiteboard.xml
tasks:
  - skill: grasp
    object: eraser
    approach_direction: [1, 0, 0]
    object_upright_direction: [0, 0, 1]
    end_position: [-0.05, 0, -0.25]      # the eraser rests on a ledge below the board
  - skill: place                         # NC-PC-a: bring the eraser onto the board face
    attach_direction: [1, 0, 0]
    start_position: inherit
    end_position: [-0.045, -0.15, 0]     # pad on the board at the strip's right end (y = -0.15)
  - skill: wipe                          # PC1-PC1: ends at start + 0.30 * wipe_direction (y = 0.15)
    surface_normal: [-1, 0, 0]           # out of the board, toward the hand
    wipe_direction: [0, 1, 0]
    wipe_length_m: 0.30
    target_force_n: 10
    start_position: inherit
  - skill: pick                          # PC-NC-a: lift the eraser off the board
    detach_direction: [-1, 0, 0]
    start_position: inherit
    end_position: [-0.095, 0.15, 0]      # the pad 5 cm off the board
  - skill: release
