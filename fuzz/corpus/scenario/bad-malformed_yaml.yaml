# expect: 6:1: malformed YAML: end of sequence flow not found
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects: [{name: cube}
