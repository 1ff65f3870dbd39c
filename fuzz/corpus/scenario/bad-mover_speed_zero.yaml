# expect: 8:12: speed: must be > 0, got 0
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
movers:
  - name: cat
    waypoints: [[0, 0, 0.15], [1, 0, 0.15]]
    speed: 0
