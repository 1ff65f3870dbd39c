name: two_blockers
description: >
  Written from the docs alone (issue 19): blocking_cube with two blockers side by side in the
  doorway. Clearing the first does not clear the way; the second must get its own subtree.
seed: 3

robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: -2.2, y: {uniform: [-0.3, 0.3]}, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}
  holding: {arm: arm, object: cube}

floor: {min: [-4, -3], max: [4, 3]}

furniture:
  - {name: wall_left, size: [0.1, 2.6, 0.8], position: [0.0, -1.7, 0.4], color: grey}
  - {name: wall_right, size: [0.1, 2.6, 0.8], position: [0.0, 1.7, 0.4], color: grey}

objects:
  - {name: cube, shape: box, size: [0.05, 0.05, 0.05], position: [-1.8, 0.0, 0.4], color: green}
  - {name: blocker_a, shape: box, size: [0.06, 0.06, 0.06], position: [0.0, -0.2, 0.03], color: blue}
  - {name: blocker_b, shape: box, size: [0.06, 0.06, 0.06], position: [0.0, 0.2, 0.03], color: blue}

regions:
  - {name: goal_zone, min: [1.8, -0.3, 0.0], max: [2.4, 0.3, 0.3]}

goals:
  - in_region(cube, goal_zone)

limits: {max_sim_time: 250}

# Before the progress monitor the robot alternated Pick/MoveAside of blocker_a and then two
# MoveTo preempting each other every tick until the time limit (250 s, 6661 halts). Now the
# monitor sees the cycle within about 20 s; the planner's answer (re-check the conflicts of the
# cycle's subtrees; else give the failing route the achievers the world offers now) runs once
# or twice, the robot falls into another cycle, and the run ends as a livelock naming it. The
# goal is not reached yet (the baseline reaches it in 28-46 s, seeds 1-5): what is expected
# here is a named end, not a success.
expect:
  outcome: livelock
  max_sim_time: 40
  failure_class: livelock
  facts:
    - started: "MoveAside(arm, blocker_a, *)"
