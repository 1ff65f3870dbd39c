name: arm_resting_on_floor
description: >
  One arm's contact is not the other arm's. The left arm's grasps fail (the side grasp is stopped
  just above the floor, and the arm stays there); the right arm's Pick is halted with its gripper
  on the floor. The drive that follows must tuck both arms: the left arm's tuck is checked
  against what the left arm touches, not against the right gripper's contact with the floor, and
  then the right arm lifts clear and tucks in turn. Before arm motions were checked per arm,
  every tuck of the left arm failed ("its start configuration touches the floor") and the robot
  never moved again.
seed: 287

robot:
  urdf: robots/dual_arm.urdf
  start: {x: -2.5, y: 0.0, theta: 0.0}
  arm_start:
    left: [0.0, -1.2, 2.4, 0.3]
    right: [0.0, -1.2, 2.4, 0.3]

floor: {min: [-4, -3], max: [4, 3]}

objects:
  # Where seed 287 drew the cube from arm_failure's range (this scenario is arm_failure without
  # its fault), to the last digit: the left arm's grasps there are marginal, and another
  # position changes the run.
  - {name: cube, shape: box, size: [0.05, 0.05, 0.05], position: [-1.0811416515608465, 0.29979774283595484, 0.025], color: green}

regions:
  - {name: goal_zone, min: [2.0, -0.3, 0.0], max: [2.6, 0.3, 0.3]}

goals:
  - in_region(cube, goal_zone)

limits: {max_sim_time: 120}

expect:
  outcome: goal_reached
  max_sim_time: 100
  facts:
    - halted: "Pick(right, cube)"
    - completed: "Place(right, cube, goal_zone#*)"
