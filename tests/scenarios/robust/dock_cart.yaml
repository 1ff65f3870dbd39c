name: dock_cart
description: >
  Written from the docs alone (issue 19): the tin goes into a dock bay between two cabinets
  on the east wall, a dock no larger than the cart. A tall service cart drives into the bay,
  parks over the dock from about 9 s to 21 s, and then drives out north. The robot needs the
  dock while the cart stands over it: path_clear(dock) sees the cart there, the robot waits
  for it (bounded by limits.wait_timeout) and then puts the tin down. Before, sampling a base
  pose for the dock counted the cart as a wall: "no free base pose from which 'arm' reaches
  'dock_zone#1'", unachievable at 10 s in 9 seeds of 10.
seed: 1

robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: -2.2, y: 2.2, theta: -0.785}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-3, -3], max: [3, 3]}

furniture:
  - {name: cabinet_north, size: [0.5, 0.5, 0.9], position: [2.6, 1.1, 0.45], color: brown}
  - {name: cabinet_south, size: [0.5, 0.5, 0.9], position: [2.6, -1.1, 0.45], color: brown}
  - {name: island, size: [1.0, 0.6, 0.75], position: [0.0, 0.3, 0.375], color: white}

objects:
  - {name: tin, shape: cylinder, radius: 0.03, length: 0.08, position: [-1.0, -1.6, 0.04], color: red}

regions:
  - {name: dock_zone, min: [2.35, -0.15, 0.0], max: [2.65, 0.15, 0.3]}

movers:
  - name: cart
    shape: box
    size: [0.6, 0.6, 0.6]
    waypoints: [[1.2, -2.6, 0.3], [2.5, 0.0, 0.3], [1.5, 2.6, 0.3]]
    speed: 0.4
    mode: once
    start_time: 2.0

events:
  - {name: cart_parks, when: {mover_at: cart, waypoint: 1}, stop_mover: cart}
  - {name: cart_leaves, when: {mover_at: cart, waypoint: 1}, delay: 12.0, start_mover: cart}

goals:
  - in_region(tin, dock_zone)

limits: {max_sim_time: 120}

expect:
  outcome: goal_reached
  max_sim_time: 60
  facts:
    - started: "WaitUntilClear(*)"
