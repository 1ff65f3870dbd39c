# expect: 5:14: goals[0]: unknown mover 'roomba'
robot:
  urdf: ../robots/tiny.urdf
goals:
  - clear_of(roomba)
