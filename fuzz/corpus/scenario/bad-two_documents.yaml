# expect: 6:1: a scenario file holds one YAML document; this is a second one
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
---
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
