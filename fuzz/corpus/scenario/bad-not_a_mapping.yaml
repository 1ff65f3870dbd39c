# expect: 2:1: a scenario is a mapping of keys (robot, objects, goals, ...)
- robot
- goals
