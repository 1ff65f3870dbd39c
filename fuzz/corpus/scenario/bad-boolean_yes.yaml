# expect: 8:13: active: expected true or false, got 'yes'
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
movers:
  - name: cat
    waypoints: [[0, 0, 0.15], [1, 0, 0.15]]
    active: yes
