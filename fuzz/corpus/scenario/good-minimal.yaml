# The smallest valid scenario: a robot and a goal. Everything else takes its default.
robot:
  urdf: ../robots/tiny.urdf
goals:
  - battery_ok
