# expect: 7:10: goals[0]: 'table' is the furniture defined at line 5, not a place
robot:
  urdf: ../robots/tiny.urdf
furniture:
  - name: table
goals:
  - near(table)
