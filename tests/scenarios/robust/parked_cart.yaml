name: parked_cart
description: >
  Written from the docs alone (issue 19): a partition with one door splits the room; the cube
  is on the robot's side, the goal region on the other. A cart drives into the doorway and
  parks there for good. Waiting is bounded (limits.wait_timeout) per mover, not per wait node:
  once the robot has waited 8 s for the cart, no WaitUntilClear for it is started again, not
  for the new placements and routes drawn behind the same door either (before, each brought a
  fresh 4 x 8 s wait: unachievable only at 133 s), and the run ends unachievable soon after,
  naming the route and the cart, not the top goal.
seed: 3

robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: -2.5, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-4, -2.5], max: [4, 2.5]}

furniture:
  - {name: wall_north, size: [0.1, 1.9, 0.8], position: [0.0, 1.55, 0.4], color: grey}
  - {name: wall_south, size: [0.1, 1.9, 0.8], position: [0.0, -1.55, 0.4], color: grey}

objects:
  - {name: cube, shape: box, size: [0.05, 0.05, 0.05], position: [-1.8, 0.3, 0.025], color: green}

regions:
  - {name: goal_zone, min: [2.7, -0.4, 0.0], max: [3.3, 0.4, 0.3]}

movers:
  - name: cart
    shape: box
    size: [0.3, 0.8, 0.6]
    waypoints: [[1.5, -1.8, 0.3], [1.5, 0.0, 0.3], [0.0, 0.0, 0.3]]
    speed: 0.6
    mode: once

goals:
  - in_region(cube, goal_zone)

limits: {max_sim_time: 300, wait_timeout: 8}

expect:
  outcome: unachievable
  max_sim_time: 30
  unachievable_condition: "path_clear(*)"
  failure_class: "unachievable:path_clear"
  facts:
    - started: "WaitUntilClear(*)"
