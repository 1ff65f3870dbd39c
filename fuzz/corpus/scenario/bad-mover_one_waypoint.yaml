# expect: 7:16: waypoints: a mover needs at least 2 waypoints, got 1
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
movers:
  - name: cat
    waypoints: [[0, 0, 0.15]]
