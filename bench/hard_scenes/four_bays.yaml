# A hard scene kept out of the CTest suite until pabt reaches it within its time: run it with
#   build/executive/pabt batch bench/hard_scenes/four_bays.yaml --seeds 1..10 --executive both -q -o four.jsonl
#   build/executive/pabt summarize four.jsonl
name: four_bays
description: >
  Written for issue 19 (goals whose order forces conflicts, 4 goals): four cubes into the
  four bays of a dead-end alcove 0.86 m wide (the base is 0.5 m, and needs its clearance),
  listed outer bay first. A cube placed in an outer bay shuts the robot out of the inner
  ones, and a base pose that reaches an inner bay stands on the bay in front of it: each
  later goal undoes the earlier ones, so the goals must be reordered (innermost first) as the
  conflicts show up, the cubes in the way moved aside and placed again.
seed: 1

robot:
  urdf: ../../scenarios/robots/single_arm.urdf
  start: {x: -2.8, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-3.5, -2.5], max: [3.5, 2.5]}

furniture:
  # The alcove: x from 0.4 to 3.5 (the floor's east edge), y from 0.0 to 0.86.
  - {name: alcove_north, size: [3.1, 0.1, 0.8], position: [1.95, 0.91, 0.4], color: grey}
  - {name: alcove_south, size: [3.1, 0.1, 0.8], position: [1.95, -0.05, 0.4], color: grey}

objects:
  - {name: cube_1, shape: box, size: [0.05, 0.05, 0.05], position: [-1.6, 1.2, 0.025], color: red}
  - {name: cube_2, shape: box, size: [0.05, 0.05, 0.05], position: [-0.9, -1.3, 0.025], color: green}
  - {name: cube_3, shape: box, size: [0.05, 0.05, 0.05], position: [-2.0, -1.0, 0.025], color: blue}
  - {name: cube_4, shape: box, size: [0.05, 0.05, 0.05], position: [-0.6, 1.5, 0.025], color: yellow}

regions:
  # bay_1 is the innermost.
  - {name: bay_1, min: [3.13, 0.33, 0.0], max: [3.37, 0.53, 0.3]}
  - {name: bay_2, min: [2.58, 0.33, 0.0], max: [2.82, 0.53, 0.3]}
  - {name: bay_3, min: [2.03, 0.33, 0.0], max: [2.27, 0.53, 0.3]}
  - {name: bay_4, min: [1.48, 0.33, 0.0], max: [1.72, 0.53, 0.3]}

goals:
  - in_region(cube_1, bay_4)
  - in_region(cube_2, bay_3)
  - in_region(cube_3, bay_2)
  - in_region(cube_4, bay_1)

limits: {max_sim_time: 400}

expect:
  outcome: goal_reached
