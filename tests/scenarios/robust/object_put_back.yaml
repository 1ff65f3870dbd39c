name: object_put_back
description: >
  Issue 19, §6: someone takes the cube away, and an event triggered by that event puts a cube
  back under the same name elsewhere, two seconds later. While the cube is gone its goal counts
  as done; limits.min_sim_time keeps the run going, and when the cube is back the goal is false
  again and the robot carries it to the bin.
seed: 5

robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: -1.5, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-3, -3], max: [3, 3]}

objects:
  - {name: cube, shape: box, size: [0.05, 0.05, 0.05], position: [0.5, 0.5, 0.025], color: red}

regions:
  - {name: bin, min: [1.0, -1.2, 0.0], max: [1.6, -0.6, 0.3]}

events:
  - {name: cube_taken, at: 0.5, remove_object: cube}
  - name: cube_put_back
    when: {event_fired: cube_taken}
    delay: 2
    add_object: {name: cube, shape: box, size: [0.05, 0.05, 0.05], position: [-0.6, 1.4, 0.025], color: red}

goals:
  - in_region(cube, bin)

limits: {max_sim_time: 90, min_sim_time: 4}

expect:
  outcome: goal_reached
  facts:
    - event_fired: cube_taken
    - event_fired: cube_put_back
    - completed: "Place(arm, cube, bin#*)"
