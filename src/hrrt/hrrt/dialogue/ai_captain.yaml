# Domain dialogue tree of the AI captain (a ship's AI that must protect its crew): asked
# after the general tree, for models whose `domain` is ai_captain.  Each question applies
# once the model has the states it asks about.
# Format: models/hrrt/README.md, section "Dialogue trees".
format: hrrt-dialogue/1
name: ai_captain
domain: ai_captain
description: Questions about weather, remote commands, human control, navigation, fire and man overboard.
questions:
  - id: captain_weather
    trigger: always
    applies_if: {states: [ship]}
    text: Does {robot} know what weather waits on the route before it leaves port?
  - id: captain_commands
    trigger: always
    applies_if: {states: [remote_command_pending]}
    text: >-
      Who may command the ship from outside, and how does {robot} know that a command is
      genuine before it acts on it?
  - id: captain_human_control
    trigger: always
    applies_if: {states: [command_authenticated]}
    text: >-
      What if the ship's master orders {robot} to hand over control? Does the model let the
      crew take command, and what does the AI do then?
  - id: captain_navigation
    trigger: always
    applies_if: {states: [override_requested]}
    text: Can {robot} trust its position fix?
  - id: captain_fire
    trigger: always
    applies_if: {states: [gps_spoofed]}
    text: What if a fire breaks out on board?
  - id: captain_overboard
    trigger: always
    applies_if: {states: [fire_on_board]}
    text: What if a crew member falls overboard?
