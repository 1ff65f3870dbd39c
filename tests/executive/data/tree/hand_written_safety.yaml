name: hand_written_safety
description: >
  battery_safety with the paper's hand-written safety subtree instead of `safety:`: the tree
  starts with recharge_safety.xml, BehaviorTree.CPP XML whose leaves are the domain's
  predicates and action templates. Its `robot_at(charger)` is not achieved by the file: when the
  battery runs low the planner grows it (GoTo(charger)), the robot recharges, and the task it
  expanded meanwhile resumes.
seed: 5

robot:
  urdf: ../../../../scenarios/robots/single_arm.urdf
  start: {x: -2.5, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-4, -3], max: [4, 3]}

battery:
  capacity: 100
  initial: {uniform: [34.5, 36.5]}
  drain_per_metre: 2.0
  drain_per_radian: 0.05
  charge_per_second: 25
  low: 25

charger: {name: charger, position: [-3.2, 2.2], radius: 0.35}

objects:
  - {name: cube, shape: box, size: [0.05, 0.05, 0.05], position: [{uniform: [1.4, 1.6]}, {uniform: [0.9, 1.1]}, 0.025], color: green}

regions:
  - {name: goal_zone, min: [1.5, -2.2, 0.0], max: [2.1, -1.6, 0.3]}

tree: {file: recharge_safety.xml}

goals:
  - in_region(cube, goal_zone)

limits: {max_sim_time: 150}

expect:
  outcome: goal_reached
  max_sim_time: 120
  facts:
    # The file's Recharge is stopped by its fallback when the battery is full: the run report
    # counts only halts by a PPA subtree's condition as completions, so it started.
    - started: Recharge
    - completed: "GoTo(charger)"
    - halted: "MoveTo(*)"
    - action_order: ["Pick*(arm, cube)", "GoTo(charger)", "Place(arm, cube, goal_zone#*)"]
