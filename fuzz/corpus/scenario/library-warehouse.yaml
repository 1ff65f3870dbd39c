name: warehouse
description: >
  A larger task: six objects to rearrange into two regions while a cleaning robot (a moving
  obstacle) crosses the room back and forth. When it crosses a route, `path_clear` fails and the
  robot waits for it to pass; everything else comes from the tree.
seed: 29

robot:
  urdf: robots/single_arm.urdf
  start: {x: -3.0, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-4, -3.5], max: [4, 3.5]}

objects:
  - {name: red_1, shape: box, size: [0.05, 0.05, 0.05], position: [{uniform: [-2.15, -1.85]}, {uniform: [1.85, 2.15]}, 0.025], color: red, tags: [red]}
  - {name: red_2, shape: box, size: [0.05, 0.05, 0.05], position: [{uniform: [-1.15, -0.85]}, {uniform: [-2.35, -2.05]}, 0.025], color: red, tags: [red]}
  - {name: red_3, shape: cylinder, radius: 0.025, length: 0.08, position: [{uniform: [1.05, 1.35]}, {uniform: [1.65, 1.95]}, 0.04], color: red, tags: [red]}
  - {name: blue_1, shape: box, size: [0.05, 0.05, 0.05], position: [{uniform: [-2.35, -2.05]}, {uniform: [-1.15, -0.85]}, 0.025], color: blue, tags: [blue]}
  - {name: blue_2, shape: sphere, radius: 0.03, position: [{uniform: [0.85, 1.15]}, {uniform: [-1.65, -1.35]}, 0.03], color: blue, tags: [blue]}
  - {name: blue_3, shape: box, size: [0.05, 0.05, 0.05], position: [{uniform: [-0.65, -0.35]}, {uniform: [0.85, 1.15]}, 0.025], color: blue, tags: [blue]}

regions:
  - {name: red_bin, min: [2.6, 1.0, 0.0], max: [3.3, 1.7, 0.3]}
  - {name: blue_bin, min: [2.6, -1.7, 0.0], max: [3.3, -1.0, 0.3]}

movers:
  - name: cleaner
    shape: cylinder
    radius: 0.2
    length: 0.12
    waypoints: [[{uniform: [0.1, 0.5]}, -3.0, 0.06], [{uniform: [0.1, 0.5]}, 3.0, 0.06]]
    speed: {uniform: [0.3, 0.4]}
    mode: back_and_forth
    color: grey

goals:
  - for_each: red
    goal: "in_region(_, red_bin)"
  - for_each: blue
    goal: "in_region(_, blue_bin)"

limits: {max_sim_time: 500}

expect:
  outcome: goal_reached
  max_sim_time: 450
  facts:
    - completed: "Place(arm, red_3, red_bin#*)"
    - completed: "Place(arm, blue_3, blue_bin#*)"
