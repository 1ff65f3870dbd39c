# expect: 8:11: mode: unknown value 'bounce'; allowed: once, loop, back_and_forth
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
movers:
  - name: cat
    waypoints: [[0, 0, 0.15], [1, 0, 0.15]]
    mode: bounce
