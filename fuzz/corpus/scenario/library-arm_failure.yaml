name: arm_failure
description: >
  Fault tolerance through a fallback. The two-armed robot gets one Place alternative per arm, the
  left arm first. The left arm breaks mid-task; its alternative fails, and the fallback moves on
  to the right arm's alternative, which finishes the task.
seed: 9

robot:
  urdf: robots/dual_arm.urdf
  start: {x: -2.5, y: 0.0, theta: 0.0}
  arm_start:
    left: [0.0, -1.2, 2.4, 0.3]
    right: [0.0, -1.2, 2.4, 0.3]

floor: {min: [-4, -3], max: [4, 3]}

objects:
  - {name: cube, shape: box, size: [0.05, 0.05, 0.05], position: [{uniform: [-1.35, -1.05]}, {uniform: [0.25, 0.55]}, 0.025], color: green}

regions:
  - {name: goal_zone, min: [2.0, -0.3, 0.0], max: [2.6, 0.3, 0.3]}

faults:
  - name: left_arm_breaks
    arm_breaks: {arm: left, at: {uniform: [6.0, 8.0]}}

goals:
  - in_region(cube, goal_zone)

limits: {max_sim_time: 120}

expect:
  outcome: goal_reached
  max_sim_time: 100
  facts:
    - fault_fired: left_arm_breaks
    - fallback_over: [Place, Place]
    - completed: "Place(right, cube, goal_zone#*)"
    - never_started: "Place(left, *)"
