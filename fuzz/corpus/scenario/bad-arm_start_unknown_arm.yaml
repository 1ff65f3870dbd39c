# expect: 6:5: arm_start: unknown arm 'middle'; the robot's arms: left, right
robot:
  urdf: ../robots/tiny.urdf
  arm_start:
    left: [0, 0]
    middle: [0, 0]
goals: [battery_ok]
