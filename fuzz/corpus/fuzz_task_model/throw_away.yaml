# Throw a can away (paper section 6: grasp, pick, bring it over the bin, release: it drops in).
# Coordinates are the scene frame's (models/scenes/bin.xml): the `work` site at the origin, on the
# table's +y edge between the can (centre (0, -0.12, -0.0025), on the table top z = -0.06) and the
# bin beside the table (inside x -0.117..0.117, y 0.023..0.257, rim z = -0.03, floor z = -0.27);
# the robot stands at -x looking +x. Positions are the grasp point's: the can's `grasp` site, its
# centre (0.0575 m above its bottom).
name: throw_away
description: grasp the can on the table, lift it, carry it over the bin, let go so that it drops in
scene: ../../models/scenes/bin.xml
tasks:
  - skill: grasp
    object: can
    approach_direction: [1, 0, 0]        # the hand reaches forward (+x) to the can's sides
    object_upright_direction: [0, 0, 1]
    end_position: [0, -0.12, -0.0025]    # the can's centre
  - skill: pick                          # PC-NC-a: off the table, 3 cm up
    detach_direction: [0, 0, 1]
    start_position: inherit
    end_position: [0, -0.12, 0.03]
  - skill: bring                         # NC-NC: up and across, over the bin's near wall
    start_position: inherit
    hand_trajectory:
      - [0, -0.06, 0.07]
      - [0, 0.04, 0.07]
    end_position: [0, 0.14, 0.07]        # above the bin's centre: the can's bottom 4.25 cm above the rim
  - skill: release                       # let go (the can drops 0.28 m to the bin's floor), back off along -x
