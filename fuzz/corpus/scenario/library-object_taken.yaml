name: object_taken
description: >
  Someone else takes the object away. Both parcels must go into the bin. When the robot comes
  within 2 m of parcel_b, on its way to fetch it, another agent takes that parcel: its goal is
  done by itself (the parcel is absent), so its subtree is skipped, the drive is halted, and
  the robot goes on with what is left (PA-BT, which takes the goals in order, has nothing left
  by then) without planning anything new. The purely reactive case of dynamic_world, without
  the parcel that arrives there (whose subtree is expanded, lazily, after the removal).
seed: 23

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
  - name: parcel_b_taken
    when: {robot_near: parcel_b, distance: 2.0}
    remove_object: parcel_b

goals:
  - for_each: parcel
    goal: "in_region(_, bin)"

limits: {max_sim_time: 90}

expect:
  outcome: goal_reached
  max_sim_time: 60
  facts:
    - event_fired: parcel_b_taken
    - halted: "MoveTo(arm, parcel_b)"
    - never_started: "Pick*(arm, parcel_b)"
    - no_expansion_after: parcel_b_taken
    - completed: "Place(arm, parcel_a, bin#*)"
