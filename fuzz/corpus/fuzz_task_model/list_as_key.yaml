name: t
scene: s.xml
tasks:
  - skill: grasp
    object: drawer
    approach_direction: [1, 0, 0]
    end_position: [0, 0, 0]
  - skill: drawer-open
    detach_direction: [-1, 0, 0]
    start_position: inherit
    end_position: [-0.15, 0, 0]
    ? [a, b]
    : 1
