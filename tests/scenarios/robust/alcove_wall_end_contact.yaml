name: alcove_wall_end_contact
description: >
  Generated (pabt generate scene --family conflicts --seed 19, issue 19), run seed 2: three
  cubes into the bays of a dead-end alcove 0.93 m wide, listed outer bay first. Leaving the
  alcove, a drive stopped against the end of its north wall, the base within one controller
  step of it. Every route planned from there was free at the planner's spacing, but the
  controller's first step grazed the wall: MoveTo failed at once, attempt after attempt, and
  the run ended unachievable at 168 s.
  MoveTo now first moves the base a few centimetres off such a contact (unstick_pose,
  planner/manipulation/back_off.hpp) and joins the route from there.
seed: 2

robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: -2.7, y: 0.213, theta: 0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-3.5, -2.5], max: [3.5, 2.5]}

furniture:
  - {name: alcove_north, size: [2.55, 0.1, 0.8], position: [2.225, -0.299, 0.4], color: grey}
  - {name: alcove_south, size: [2.55, 0.1, 0.8], position: [2.225, -1.328, 0.4], color: grey}

objects:
  - {name: item_1, shape: box, size: [0.05, 0.05, 0.05], position: [-1.067, 1.034, 0.025], color: blue}
  - {name: item_2, shape: box, size: [0.05, 0.05, 0.05], position: [-1.128, -1.623, 0.025], color: red}
  - {name: item_3, shape: box, size: [0.05, 0.05, 0.05], position: [-1.052, 0.049, 0.025], color: blue}

regions:
  - {name: bay_1, min: [3.13, -0.914, 0], max: [3.37, -0.714, 0.3]}
  - {name: bay_2, min: [2.58, -0.914, 0], max: [2.82, -0.714, 0.3]}
  - {name: bay_3, min: [2.03, -0.914, 0], max: [2.27, -0.714, 0.3]}

goals:
  - in_region(item_1, bay_3)
  - in_region(item_2, bay_2)
  - in_region(item_3, bay_1)

limits: {max_sim_time: 230}

expect:
  outcome: goal_reached
