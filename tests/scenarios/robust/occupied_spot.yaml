name: occupied_spot
description: >
  Two goal spots that only one object fits, each occupied by another object (issue 19, a goal
  region occupied by another object): one on a table, its occupant (the mug) with no goal of
  its own, so it must be moved somewhere it blocks nothing; one on the floor, its occupant (the
  lid) with its own goal, listed last. Room is made first (Pick the occupant, MakeRoom or, once
  it is lifted, a PutDown that keeps clear of the spot), then the item is placed.
seed: 1

robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: -2.5, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-4, -3], max: [4, 3]}

furniture:
  - {name: table, size: [0.7, 0.5, 0.6], position: [1.5, -0.8, 0.3], color: brown}

objects:
  - {name: mug, shape: cylinder, radius: 0.025, length: 0.08, position: [1.3, -0.8, 0.64], color: grey}
  - {name: lid, shape: box, size: [0.05, 0.05, 0.05], position: [1.0, 1.0, 0.025], color: grey}
  - {name: item_a, shape: box, size: [0.05, 0.05, 0.05], position: [-1.0, -1.2, 0.025], color: red}
  - {name: item_b, shape: box, size: [0.05, 0.05, 0.05], position: [-1.2, 0.8, 0.025], color: blue}

# 8 cm squares for the centre: with an occupant at the centre no 5 cm cube fits; empty, one does.
regions:
  - {name: table_spot, min: [1.26, -0.84, 0.6], max: [1.34, -0.76, 0.9]}
  - {name: floor_spot, min: [0.96, 0.96, 0.0], max: [1.04, 1.04, 0.3]}
  - {name: store, min: [-0.8, 1.5, 0.0], max: [-0.2, 2.1, 0.3]}

goals:
  - in_region(item_a, table_spot)
  - in_region(item_b, floor_spot)
  - in_region(lid, store)

limits: {max_sim_time: 300}

# Before room could be made, both executives ended at t = 0, unachievable, naming
# in_region(item_a, table_spot): "no collision-free placement of 'item_a' fits".
expect:
  outcome: goal_reached
  facts:
    - action_order: ["Pick(arm, mug)", "Place(arm, item_a, table_spot#*)"]
    - action_order: ["Pick(arm, lid)", "Place(arm, item_b, floor_spot#*)", "Place(arm, lid, store#*)"]
