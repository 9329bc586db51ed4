# Wipe a strip of the whiteboard with the eraser (paper section 4.3: PC1-PC1, the wipe at f_c).
# Coordinates are the scene frame's (models/scenes/whiteboard.xml: the `work` site at the origin,
# the centre of the marked strip on the board face x = 0, which faces the robot at -x). Positions
# are the grasp point's (the eraser's `grasp` site); its pad face is 0.045 m ahead (+x) of it.
name: wipe
description: take the eraser from the ledge, press it on the board, wipe the strip, lift it off, put it back
scene: ../../models/scenes/whiteboard.xml
tasks:
  - skill: grasp
    object: eraser
    approach_direction: [1, 0, 0]        # the hand reaches forward to the eraser's back half
    object_upright_direction: [0, 0, 1]
    end_position: [-0.05, 0, -0.25]      # the eraser rests on a ledge below the board
  - skill: pick                          # PC-NC-a: lift it off the ledge
    detach_direction: [0, 0, 1]
    start_position: inherit
    end_position: [-0.05, 0, -0.22]
  - skill: bring                         # NC-NC: back from the board, then in front of the strip's right end
    start_position: inherit
    hand_trajectory:                     # the pad 6.5 cm off the board (the scene may stand 2-3 cm off)
      - [-0.11, 0, -0.20]
    end_position: [-0.11, -0.15, 0]
  - skill: place                         # NC-PC-a: onto the board face until the contact force says so
    attach_direction: [1, 0, 0]
    start_position: inherit
    end_position: [-0.045, -0.15, 0]
  - skill: wipe                          # PC1-PC1: along the strip at f_c
    surface_normal: [-1, 0, 0]           # out of the board, toward the hand
    wipe_direction: [0, 1, 0]
    wipe_length_m: 0.30
    target_force_n: 10
    start_position: inherit
  - skill: pick                          # PC-NC-a: lift the pad off the board, 4.5 cm
    detach_direction: [-1, 0, 0]
    start_position: inherit
    end_position: [-0.09, 0.15, 0]
  - skill: bring                         # NC-NC: back above the ledge, the pad 3 cm off the board
    start_position: inherit
    end_position: [-0.075, 0, -0.20]
  - skill: place                         # NC-PC-a: down onto the ledge (12 cm deep), 2.5 cm further out
    attach_direction: [0, 0, -1]
    start_position: inherit
    end_position: [-0.075, 0, -0.25]
  - skill: release
