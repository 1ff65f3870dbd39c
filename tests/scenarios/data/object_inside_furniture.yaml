# The cube's centre is 10 cm inside the table top.
robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: 0.0, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}
floor: {min: [-3, -3], max: [3, 3]}
furniture:
  - {name: table, size: [0.8, 0.8, 0.7], position: [2.0, 0.0, 0.35]}
objects:
  - {name: cube, size: [0.05, 0.05, 0.05], position: [2.0, 0.0, 0.6]}
goals: ["holding(arm, cube)"]
