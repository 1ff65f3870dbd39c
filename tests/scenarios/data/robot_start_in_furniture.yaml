# The robot starts inside the table.
robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: 0.0, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}
floor: {min: [-3, -3], max: [3, 3]}
furniture:
  - {name: table, size: [0.8, 0.8, 0.7], position: [0.2, 0.0, 0.35]}
objects:
  - {name: cube, size: [0.05, 0.05, 0.05], position: [1.5, 0.0, 0.025]}
goals: ["holding(arm, cube)"]
