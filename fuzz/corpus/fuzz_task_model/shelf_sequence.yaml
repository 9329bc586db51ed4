# Move a cup from the lower board of a shelf to the upper one (paper section 6: grasp, pick, three
# bring segments around the shelf board, place, release).
# Coordinates are the scene frame's (models/scenes/shelf.xml): the `work` site at the origin,
# 0.03 m in front of the shelf's front plane (x = 0.03), halfway between the lower board's top
# (z = -0.08) and the upper board's top (z = 0.12); the robot stands at -x looking +x. Positions
# are the grasp point's: the cup's `grasp` site, its centre (0.045 m above its bottom). The cup
# reaches 0.035 m toward -x and 0.058 m toward +x (its handle) of that point.
# The via-points of each bring segment are at most 0.10 m apart: the executor moves the hand in a
# straight line only for steps up to 0.15 m (longer ones go through joint space, whose path could
# cut the corner round the board).
name: shelf_sequence
description: grasp the cup on the lower board, lift it, take it out of the compartment, up past the upper board's front edge, in over the board, set it down on the board, let go
scene: ../../models/scenes/shelf.xml
tasks:
  - skill: grasp
    object: cup
    approach_direction: [1, 0, 0]        # the hand reaches into the lower compartment (+x)
    object_upright_direction: [0, 0, 1]
    end_position: [0.10, 0, -0.035]      # the cup's centre on the lower board
  - skill: pick                          # PC-NC-a: off the lower board, 3 cm up
    detach_direction: [0, 0, 1]
    start_position: inherit
    end_position: [0.10, 0, -0.005]      # bottom 3 cm above the lower board, top 6.2 cm below the upper one
  - skill: bring                         # NC-NC 1: out of the lower compartment toward the robot
    start_position: inherit
    hand_trajectory:
      - [0.0, 0, -0.005]
    end_position: [-0.08, 0, -0.005]     # the cup's handle 5.2 cm in front of the boards' front edge
  - skill: bring                         # NC-NC 2: up in front of the upper board's front edge
    start_position: inherit
    hand_trajectory:
      - [-0.08, 0, 0.095]
    end_position: [-0.08, 0, 0.19]       # the cup's bottom 2.5 cm above the upper board's top
  - skill: bring                         # NC-NC 3: in over the upper board
    start_position: inherit
    hand_trajectory:
      - [0.01, 0, 0.19]
    end_position: [0.10, 0, 0.19]        # above the target site (0.10, 0, 0.12)
  - skill: place                         # NC-PC-a: down onto the upper board until the contact force says so
    attach_direction: [0, 0, -1]
    start_position: inherit
    end_position: [0.10, 0, 0.165]       # the cup's centre standing on the board (top z = 0.12)
  - skill: release                       # let go, back off along -x out of the compartment
