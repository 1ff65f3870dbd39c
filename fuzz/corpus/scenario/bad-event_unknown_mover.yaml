# expect: 8:18: start_mover: unknown mover 'roomba'
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
events:
  - name: go
    at: 1
    start_mover: roomba
