# robot.arm_start gives 6 values to the 4-joint arm: run refused it, validate did not.
robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: 0.0, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3, 0.0, 0.0]}
floor: {min: [-3, -3], max: [3, 3]}
objects:
  - {name: cube, size: [0.05, 0.05, 0.05], position: [0.6, 0.0, 0.025]}
goals: ["holding(arm, cube)"]
