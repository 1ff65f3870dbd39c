name: moving_obstacle
description: >
  The demo. Place the green cube in the goal region at the end of a corridor. While the robot
  carries it, someone rolls a ball into its way: `path_clear` fails and the tree grows a
  clear-the-way subtree (push the ball aside, or carry it aside). The ball is rolled away again
  before the robot gets to push it: the condition holds again, the subtree is dropped, and the
  robot goes on without pushing and without planning anything new.
seed: 7

robot:
  urdf: robots/single_arm.urdf
  start: {x: -2.6, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-4, -2.5], max: [4, 2.5]}

furniture:
  - {name: corridor_north, size: [3.0, 0.1, 0.8], position: [0.5, 1.25, 0.4], color: grey}
  - {name: corridor_south, size: [3.0, 0.1, 0.8], position: [0.5, -1.25, 0.4], color: grey}

objects:
  - {name: cube, shape: box, size: [0.05, 0.05, 0.05], position: [{uniform: [-2.0, -1.6]}, {uniform: [0.2, 0.5]}, 0.025], color: green}
  - {name: ball, shape: sphere, radius: 0.12, position: [0.6, 1.0, 0.12], mass: 0.5, color: red}

regions:
  - {name: goal_zone, min: [2.7, -0.4, 0.0], max: [3.3, 0.4, 0.3]}

events:
  - name: ball_rolls_in
    when: {holding: cube}
    delay: {uniform: [0.8, 1.2]}
    move_object: {object: ball, position: [{uniform: [0.5, 0.7]}, {uniform: [-0.05, 0.05]}, 0.12], duration: {uniform: [1.3, 1.7]}}
  - name: ball_rolls_away
    when: {holding: cube}
    delay: {uniform: [5.0, 5.6]}
    move_object: {object: ball, position: [0.6, -1.0, 0.12], duration: 1.5}

goals:
  - in_region(cube, goal_zone)

limits: {max_sim_time: 90}

expect:
  outcome: goal_reached
  max_sim_time: 60
  max_expansions: 12
  facts:
    - event_fired: ball_rolls_in
    - event_fired: ball_rolls_away
    - fallback_over: [PushAside, MoveAside]
    - halted: "GoTo(push(ball))"
    - never_started: "PushAside(*)"
    - never_started: "MoveAside(*)"
    - no_expansion_after: ball_rolls_away
    - completed: "Place(arm, cube, goal_zone#*)"
