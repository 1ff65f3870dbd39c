# expect: 8:5: duplicate key 'mass' in object (first at line 7)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    mass: 0.2
    mass: 0.3
