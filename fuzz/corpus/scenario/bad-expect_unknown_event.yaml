# expect: 11:20: event_fired: unknown event 'throw_bal' (did you mean 'throw_ball'?)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
events:
  - name: throw_ball
    at: 1
    set_battery: 50
expect:
  facts:
    - event_fired: throw_bal
