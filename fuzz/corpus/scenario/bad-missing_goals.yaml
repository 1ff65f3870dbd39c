# expect: 2:1: missing required key 'goals' at the top level
robot:
  urdf: ../robots/tiny.urdf
