# expect: 6:12: outcome: unknown value 'goal_reachd' (did you mean 'goal_reached'?); allowed: goal_reached, unachievable, time_limit, livelock
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
expect:
  outcome: goal_reachd
