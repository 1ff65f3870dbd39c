# expect: 11:11: duplicate name 'cube' (already used by the object at line 6)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
regions:
  - name: goal_zone
    min: [0, 0, 0]
    max: [1, 1, 1]
  - name: cube
    min: [0, 0, 0]
    max: [1, 1, 1]
