# expect: 8:5: unknown key 'fact' in expect's replan overrides (did you mean 'facts'?); allowed: outcome, max_sim_time, min_sim_time, max_expansions, min_expansions, unachievable_condition, failure_class, min_conflicts, max_conflicts, min_priority_moves, max_priority_moves, first_action, expansions_of, facts, pabt, replan
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
expect:
  outcome: goal_reached
  replan:
    fact:
      - started: "MoveTo(*)"
