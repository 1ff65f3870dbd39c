# A goal region at the back of a bench 0.5 m deep against the north wall: low enough to reach by
# height, but from no collision-free base pose does an arm reach any point of it.
robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: 0.0, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}
floor: {min: [-3, -3], max: [3, 3]}
furniture:
  - {name: wall, size: [6.0, 0.1, 1.0], position: [0.0, 2.05, 0.5]}
  - {name: bench, size: [1.6, 0.5, 0.8], position: [0.0, 1.75, 0.4]}
objects:
  - {name: cube, size: [0.05, 0.05, 0.05], position: [1.0, 0.0, 0.025]}
regions:
  - {name: bench_back, min: [-0.6, 1.92, 0.8], max: [0.6, 1.99, 1.0]}
goals: ["in_region(cube, bench_back)"]
