# Tools at the back edge of a bench 0.5 m deep against the north wall: tall enough to reach by
# height, but the base cannot get near enough from any collision-free pose (the bench and the
# wall keep it 0.5 m + its own half depth away), so every run fails at its first MoveTo.
robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: 0.0, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}
floor: {min: [-3, -3], max: [3, 3]}
furniture:
  - {name: wall, size: [6.0, 0.1, 1.0], position: [0.0, 2.05, 0.5]}
  - {name: bench, size: [1.6, 0.5, 0.8], position: [0.0, 1.75, 0.4]}
objects:
  - {name: wrench, size: [0.04, 0.04, 0.1], position: [0.3, 1.96, 0.85]}
regions:
  - {name: tray, min: [-1.5, -1.5, 0.0], max: [-1.0, -1.0, 0.2]}
goals: ["in_region(wrench, tray)"]
