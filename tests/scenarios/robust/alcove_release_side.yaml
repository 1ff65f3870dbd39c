name: alcove_release_side
description: >
  Generated (pabt generate scene --family conflicts --seed 6, issue 19; the scene of
  alcove_three_bays.yaml, another run seed): three cubes into the bays of a dead-end alcove
  0.85 m wide, listed outer bay first. The base pose drawn for placing item_2 in bay_2 stood
  deeper in the alcove than the bay, so the drive there passed over the release point, and
  after the release the robot was shut in behind the cube it had placed: the way out to item_1
  ran into item_2, which it moved aside and placed again, and the run reached the generator's
  time limit (230 s).
  A release is now bound to a base pose whose route keeps clear of the release point
  (RouteBinder::route_passes_release) whenever a few draws offer one.
seed: 1

robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: -2.7, y: -0.138, theta: 0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-3.5, -2.5], max: [3.5, 2.5]}

furniture:
  - {name: alcove_north, size: [2.55, 0.1, 0.8], position: [2.225, 0.91, 0.4], color: grey}
  - {name: alcove_south, size: [2.55, 0.1, 0.8], position: [2.225, -0.043, 0.4], color: grey}

objects:
  - {name: item_1, shape: box, size: [0.05, 0.05, 0.05], position: [-0.589, 0.337, 0.025], color: green}
  - {name: item_2, shape: box, size: [0.05, 0.05, 0.05], position: [-1.455, 0.971, 0.025], color: green}
  - {name: item_3, shape: box, size: [0.05, 0.05, 0.05], position: [-0.05, -1.096, 0.025], color: red}

regions:
  - {name: bay_1, min: [3.13, 0.333, 0], max: [3.37, 0.533, 0.3]}
  - {name: bay_2, min: [2.58, 0.333, 0], max: [2.82, 0.533, 0.3]}
  - {name: bay_3, min: [2.03, 0.333, 0], max: [2.27, 0.533, 0.3]}

goals:
  - in_region(item_1, bay_3)
  - in_region(item_2, bay_2)
  - in_region(item_3, bay_1)

limits: {max_sim_time: 230}

expect:
  outcome: goal_reached
