# expect: 3:9: robot URDF '../robots/missing.urdf' not found (resolved to <data>/robots/missing.urdf)
robot:
  urdf: ../robots/missing.urdf
goals: [battery_ok]
