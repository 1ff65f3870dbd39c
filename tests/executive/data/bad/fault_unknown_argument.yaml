# expect: 8:50: action: unknown name 'cub': not an object, region, mover or arm of this scenario
robot:
  urdf: ../robots/tiny.urdf
objects:
  - {name: cube, position: [0, 0, 0.05]}
goals: [battery_ok]
faults:
  - {name: f, action_fails: {action: "Pick(left, cub)", on_attempt: 1}}
