name: blocking_cube
description: >
  The paper's conflict case. The robot holds the cube that must go to the goal zone beyond a
  doorway, but another cube blocks the doorway. Carrying the blocker away needs the free hand, so
  the robot must put its cube down first: the new put-down subtree undoes `holding(arm, cube)`,
  which the goal's sequence needs, so its priority is increased until the conflict is gone:
  clearing the way goes ahead of holding the cube. The robot puts its cube down and picks the
  blocker up (a held object no longer blocks the way); to pick its cube up again it needs the
  hand, so it puts the blocker down clear of its routes, picks the cube and places it.
seed: 3

robot:
  urdf: robots/single_arm.urdf
  start: {x: -2.2, y: {uniform: [-0.3, 0.3]}, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}
  holding: {arm: arm, object: cube}

floor: {min: [-4, -3], max: [4, 3]}

furniture:
  - {name: wall_left, size: [0.1, 2.6, 0.8], position: [0.0, -1.7, 0.4], color: grey}
  - {name: wall_right, size: [0.1, 2.6, 0.8], position: [0.0, 1.7, 0.4], color: grey}

objects:
  - {name: cube, shape: box, size: [0.05, 0.05, 0.05], position: [-1.8, 0.0, 0.4], color: green}
  - {name: blocker, shape: box, size: [0.06, 0.06, 0.06], position: [0.0, {uniform: [-0.15, 0.15]}, 0.03], color: blue}

regions:
  - {name: goal_zone, min: [1.8, -0.3, 0.0], max: [2.4, 0.3, 0.3]}

goals:
  - in_region(cube, goal_zone)

limits: {max_sim_time: 150}

expect:
  outcome: goal_reached
  max_sim_time: 120
  facts:
    - conflict_resolved: true
    - action_order: ["PutDown(arm, cube)", "Pick*(arm, blocker)", "PutDown(arm, blocker)",
                     "Pick*(arm, cube)", "Place(arm, cube, goal_zone#*)"]
