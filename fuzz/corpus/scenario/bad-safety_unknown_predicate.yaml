# expect: 5:10: safety[0]: unknown predicate 'battery_okay' (did you mean 'battery_ok'?); known: in_region, holding, hand_empty, near, robot_at, battery_ok, clear_of
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
safety: [battery_okay]
