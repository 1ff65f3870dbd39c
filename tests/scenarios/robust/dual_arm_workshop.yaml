name: dual_arm_workshop
description: >
  Written from the docs alone (issue 19): a dual-arm robot tidies a workshop. A wrench and a
  screwdriver lie in the back half of a bench that stands against the north wall; both go into a
  crate in the south-east corner, behind a partition. The first grasp fails (an injected
  fault). Every goal has one Place alternative per arm, and each Place one Pick per grasp family:
  once one hand holds a tool, the other arm's grasps of it must fail at once instead of sending
  the robot (and the held tool) to where the empty hand would reach it.
seed: 3

robot:
  urdf: ../../../scenarios/robots/dual_arm.urdf
  start: {x: -2.2, y: -1.6, theta: 0.8}
  arm_start:
    left: [0.0, -1.2, 2.4, 0.3]
    right: [0.0, -1.2, 2.4, 0.3]

floor: {min: [-3, -3], max: [3, 3]}

furniture:
  - {name: bench, size: [1.6, 0.45, 0.75], position: [-0.8, 2.7, 0.375], color: brown}
  - {name: partition, size: [0.1, 3.0, 1.2], position: [0.6, -1.5, 0.6], color: grey}
  - {name: crate, size: [0.5, 0.5, 0.3], position: [2.6, -2.6, 0.15], color: [0.6, 0.45, 0.2]}

objects:
  - {name: wrench, shape: box, size: [0.05, 0.05, 0.04], position: [{uniform: [-1.4, -0.9]}, {uniform: [2.62, 2.68]}, 0.77], color: grey}
  - {name: screwdriver, shape: cylinder, radius: 0.02, length: 0.12, position: [{uniform: [-0.7, -0.2]}, {uniform: [2.62, 2.68]}, 0.81], color: red}

regions:
  - {name: crate_top, min: [2.4, -2.8, 0.3], max: [2.8, -2.4, 0.5]}

faults:
  - name: first_grasp_fails
    action_fails: {action: Pick, on_attempt: 1}

goals:
  - in_region(wrench, crate_top)
  - in_region(screwdriver, crate_top)

limits: {max_sim_time: 300}

# Seed 3: the left arm's second top-down grasp takes the wrench. Before grasps needed
# not_held(object), the right arm's Place alternative then drove to the wrench in the left hand,
# its side grasp closed on it ("the grasp missed 'wrench'"), the arms ended up tangled ("'left'
# cannot move: the arm's goal configuration touches 'robot/right_forearm'") and the run ended
# unachievable naming reachable(right, wrench) at 26 s.
expect:
  outcome: goal_reached
  max_sim_time: 90
  facts:
    - fault_fired: first_grasp_fails
    - completed: "Place(left, wrench, crate_top#*)"
    - never_started: "PickSide(right, wrench)"
