# Place a box on a plate (paper section 6: grasp, pick, bring, place, release).
# Coordinates are the scene frame's (models/scenes/plate_table.xml): the `work` site at the origin,
# midway between the box standing on the table (centre (0, -0.12, 0)) and the plate (its floor's
# top centre, site `plate_centre`, at (0, 0.12, -0.018)); the robot stands at -x looking +x.
# Positions are the grasp point's: the box's `grasp` site, its centre.
name: place_on_plate
description: grasp the box on the table, lift it, carry it over the plate's rim, set it down on the plate, let go
scene: ../../models/scenes/plate_table.xml
tasks:
  - skill: grasp
    object: box
    approach_direction: [1, 0, 0]        # the hand reaches forward (+x) to the box's sides
    object_upright_direction: [0, 0, 1]
    end_position: [0, -0.12, 0]          # the box's centre
  - skill: pick                          # PC-NC-a: off the table, 5 cm up
    detach_direction: [0, 0, 1]
    start_position: inherit
    end_position: [0, -0.12, 0.05]
  - skill: bring                         # NC-NC: an arc over the rim to above the plate's centre
    start_position: inherit
    hand_trajectory:
      - [0, 0, 0.07]
    end_position: [0, 0.12, 0.05]        # the box's bottom 4.8 cm above the plate's floor, 3.0 above its rim
  - skill: place                         # NC-PC-a: down onto the plate until the contact force says so
    attach_direction: [0, 0, -1]
    start_position: inherit
    end_position: [0, 0.12, 0.012]       # the box's centre standing on the floor (top z = -0.018)
  - skill: release                       # let go, back off along -x
