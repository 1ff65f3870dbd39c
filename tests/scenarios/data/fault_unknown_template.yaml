# The fault names an action template the domain does not have: it would never fire.
robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: 0.0, y: 0.0, theta: 0.0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}
floor: {min: [-3, -3], max: [3, 3]}
objects:
  - {name: cube, size: [0.05, 0.05, 0.05], position: [1.0, 0.0, 0.025]}
goals: ["holding(arm, cube)"]
faults:
  - {name: slips, action_fails: {action: "Grasp(arm, cube)", on_attempt: 1}}
