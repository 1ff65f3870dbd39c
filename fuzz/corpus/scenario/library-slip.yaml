name: slip
description: >
  The held cube slips out of the gripper while the robot carries it, and falls. Holding it fails
  again, and the subtree that achieved it is simply ticked again: the robot picks the cube up
  where it fell and goes on, without any re-planning.
seed: 19

robot:
  urdf: robots/single_arm.urdf
  start: {x: -2.5, y: 0.5, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-4, -3], max: [4, 3]}

objects:
  - {name: cube, shape: box, size: [0.05, 0.05, 0.05], position: [{uniform: [-1.7, -1.3]}, {uniform: [0.6, 1.0]}, 0.025], color: green}

regions:
  - {name: goal_zone, min: [2.0, -0.3, 0.0], max: [2.6, 0.3, 0.3]}

faults:
  - name: cube_slips
    slip: {object: cube, after: {uniform: [2.5, 3.5]}, count: 1}

goals:
  - in_region(cube, goal_zone)

limits: {max_sim_time: 90}

expect:
  outcome: goal_reached
  max_sim_time: 75
  facts:
    - fault_fired: cube_slips
    - no_expansion_after: cube_slips
    - action_order: ["Pick*(arm, cube)", "Pick*(arm, cube)", "Place(arm, cube, goal_zone#*)"]
