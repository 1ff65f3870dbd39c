# expect: 4:8: goals: expected at least one goal, got none
robot:
  urdf: ../robots/tiny.urdf
goals: []
