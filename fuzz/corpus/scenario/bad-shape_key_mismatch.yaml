# expect: 8:5: 'radius' does not apply to a box (it uses 'size')
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    shape: box
    radius: 0.05
