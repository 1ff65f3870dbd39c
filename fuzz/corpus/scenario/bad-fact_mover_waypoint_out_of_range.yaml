# expect: 10:37: waypoint: mover 'cat' has waypoints 0 to 1, got 2
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
movers:
  - name: cat
    waypoints: [[0, 0, 0.15], [1, 0, 0.15]]
events:
  - name: e
    when: {mover_at: cat, waypoint: 2}
    stop_mover: cat
