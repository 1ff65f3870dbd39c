# expect: 7:12: shape: unknown value 'sphre' (did you mean 'sphere'?); allowed: box, sphere, cylinder
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    shape: sphre
