# expect: 4:18: arm: unknown arm 'lft' (did you mean 'left'?); the robot's arms: left, right
robot:
  urdf: ../robots/tiny.urdf
  holding: {arm: lft, object: cube}
goals: [battery_ok]
objects:
  - name: cube
