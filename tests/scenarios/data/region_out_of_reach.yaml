# A shelf top at 1.9 m: the single arm's TCP never gets that high.
robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: 0.0, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}
floor: {min: [-3, -3], max: [3, 3]}
furniture:
  - {name: shelf, size: [0.4, 0.8, 1.9], position: [2.0, 0.0, 0.95]}
objects:
  - {name: cube, size: [0.05, 0.05, 0.05], position: [1.0, 0.0, 0.025]}
regions:
  - {name: shelf_top, min: [1.8, -0.4, 1.9], max: [2.2, 0.4, 2.1]}
goals: ["in_region(cube, shelf_top)"]
