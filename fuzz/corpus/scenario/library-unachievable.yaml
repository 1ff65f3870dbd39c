name: unachievable
description: >
  A goal no action can achieve: the target region is smaller than the cube's footprint, so no
  placement fits. The planner names the condition and says why, after a bounded number of
  expansions, at once.
seed: 23

robot:
  urdf: robots/single_arm.urdf
  start: {x: 0.0, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-3, -3], max: [3, 3]}

objects:
  - {name: cube, shape: box, size: [0.05, 0.05, 0.05], position: [{uniform: [0.4, 0.8]}, {uniform: [-0.2, 0.2]}, 0.025], color: green}

regions:
  - {name: tiny_zone, min: [1.5, 1.5, 0.0], max: [{uniform: [1.52, 1.54]}, {uniform: [1.52, 1.54]}, 0.3]}

goals:
  - in_region(cube, tiny_zone)

limits: {max_sim_time: 60}

expect:
  outcome: unachievable
  unachievable_condition: in_region(cube, tiny_zone)
  max_sim_time: 1.0
  max_expansions: 1
