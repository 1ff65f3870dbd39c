# The office robot serves a coffee (examples/office_executive, docs/writing-a-domain.md). The
# robot starts in the office; the coffee machine is in the kitchen, behind a door off the
# corridor. Only the goal is given: PA-BT grows the tree that drives to the corridor, opens
# the door, enters the kitchen, brews and brings the coffee back. The door swings shut while
# the robot is on its way in: the precondition `door_open(kitchen_door)` fails under the
# running GoTo(kitchen), which is halted, and the subtree that opened the door opens it again
# (no new expansion: the tree already knows how).
#
# `pabt test coffee.yaml` loads the domain from its plugin, office_domain.so: from this folder,
# or from a folder on PABT_PLUGIN_PATH (docs/writing-a-domain.md, "As a plugin").
name: office_coffee
domain: {name: office, plugin: office_domain.so}
facts: [robot_at(office)]
changes:
  - {name: door_swings_shut, at: 4.0, removes: [door_open(kitchen_door)]}
goals: [served(coffee)]
limits: {max_sim_time: 60}
expect:
  outcome: goal_reached
  max_sim_time: 20
  first_action: GoTo(corridor)
  facts:
    - event_fired: door_swings_shut
    - halted: GoTo(kitchen)
    - action_order: [OpenDoor(kitchen_door), GoTo(kitchen), MakeCoffee(coffee), Serve(coffee)]
  # The replanning baseline runs a plan whose steps check their preconditions when they start:
  # its GoTo(kitchen) fails when the door shuts (nothing halts it), and the new plan opens the
  # door again. Its facts, in place of the ones above (docs/scenario-format.md, expect).
  replan:
    facts:
      - event_fired: door_swings_shut
      - never_started: CloseDoor(*)
      - action_order: [OpenDoor(kitchen_door), OpenDoor(kitchen_door), GoTo(kitchen), Serve(coffee)]
