name: dynamic_world
description: >
  Other agents change the world. Every parcel must go into the bin. A new parcel is dropped in
  while the robot works: its goal joins the tree and is expanded. Another agent takes away the
  parcel the robot is about to fetch: that goal is done by itself (the parcel is absent), so its
  subtree is skipped without planning and the robot goes on to the next parcel.
seed: 17

robot:
  urdf: robots/single_arm.urdf
  start: {x: -2.5, y: -1.5, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-4, -3], max: [4, 3]}

objects:
  - {name: parcel_a, shape: box, size: [0.05, 0.05, 0.05], position: [{uniform: [-1.7, -1.3]}, {uniform: [-1.4, -1.0]}, 0.025], color: yellow, tags: [parcel]}
  - {name: parcel_b, shape: box, size: [0.05, 0.05, 0.05], position: [{uniform: [2.3, 2.7]}, {uniform: [1.8, 2.2]}, 0.025], color: yellow, tags: [parcel]}

regions:
  - {name: bin, min: [0.0, -2.2, 0.0], max: [0.6, -1.6, 0.3]}

events:
  - name: parcel_c_arrives
    at: {uniform: [3.0, 6.0]}
    add_object: {name: parcel_c, shape: box, size: [0.05, 0.05, 0.05], position: [{uniform: [-1.2, -0.8]}, {uniform: [1.3, 1.7]}, 0.025], color: yellow, tags: [parcel]}
  - name: parcel_b_taken
    when: {in_region: bin, object: parcel_a}
    delay: {uniform: [2.0, 4.0]}
    remove_object: parcel_b

goals:
  - for_each: parcel
    goal: "in_region(_, bin)"

limits: {max_sim_time: 150}

expect:
  outcome: goal_reached
  max_sim_time: 120
  facts:
    - event_fired: parcel_c_arrives
    - event_fired: parcel_b_taken
    - halted: "MoveTo(arm, parcel_b)"
    - never_started: "Pick*(arm, parcel_b)"
    - completed: "Place(arm, parcel_c, bin#*)"
