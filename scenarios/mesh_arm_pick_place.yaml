name: mesh_arm_pick_place
description: >
  The robot of the published style, collision-wise: mesh_arm is single_arm with every link's
  collision geometry an STL or COLLADA mesh (scaled with <mesh scale>) in the package
  pabt_mesh_arm, found through robot.packages. It picks two parcels from the floor and puts
  them into the bin: the link bodies collide as the meshes' convex hulls in FCL and Bullet.
seed: 5

robot:
  urdf: robots/mesh_arm.urdf
  packages: {pabt_mesh_arm: robots/pabt_mesh_arm}
  start: {x: -2.5, y: -1.5, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-4, -3], max: [4, 3]}

objects:
  - {name: parcel_a, shape: box, size: [0.05, 0.05, 0.05], position: [{uniform: [-1.7, -1.3]}, {uniform: [-1.4, -1.0]}, 0.025], color: yellow, tags: [parcel]}
  - {name: parcel_b, shape: box, size: [0.05, 0.05, 0.05], position: [{uniform: [1.3, 1.7]}, {uniform: [0.8, 1.2]}, 0.025], color: yellow, tags: [parcel]}

regions:
  - {name: bin, min: [0.0, -2.2, 0.0], max: [0.6, -1.6, 0.3]}

goals:
  - for_each: parcel
    goal: "in_region(_, bin)"

limits: {max_sim_time: 120}

expect:
  outcome: goal_reached
  max_sim_time: 100
  facts:
    - completed: "Place(arm, parcel_a, bin#*)"
    - completed: "Place(arm, parcel_b, bin#*)"
