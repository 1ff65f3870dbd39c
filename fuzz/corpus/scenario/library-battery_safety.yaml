name: battery_safety
description: >
  Safety first. `battery_ok` stands at the highest priority of the tree. Halfway through the
  task the battery runs low: the safety condition fails, is expanded into going to the charger
  and recharging, which preempts the task; once charged the task resumes where it stopped. No
  expansion or priority change ever places anything ahead of the safety subtree.
seed: 5

robot:
  urdf: robots/single_arm.urdf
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

safety: [battery_ok]

goals:
  - in_region(cube, goal_zone)

limits: {max_sim_time: 150}

expect:
  outcome: goal_reached
  max_sim_time: 120
  facts:
    - completed: Recharge
    - halted: "MoveTo(*)"
    - action_order: ["Pick*(arm, cube)", Recharge, "Place(arm, cube, goal_zone#*)"]
