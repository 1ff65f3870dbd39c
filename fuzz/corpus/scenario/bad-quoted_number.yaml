# expect: 7:11: mass: expected a number, got the string "0.2" (write numbers without quotes)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    mass: "0.2"
