# Domain dialogue tree of the Mars science team (rover, scout drone, Earth's delayed
# approval): asked after the general tree, for models whose `domain` is mars_science.  Each
# question applies once the model has the states it asks about, so each answer opens the
# next question.  Format: models/hrrt/README.md, section "Dialogue trees".
format: hrrt-dialogue/1
name: mars_science
domain: mars_science
description: Mars questions about the link with Earth, weather, power, terrain, time delay and the drill.
questions:
  - id: mars_link_lost
    trigger: always
    applies_if: {states: [approval_requested]}
    text: >-
      Drilling waits for Earth's approval. What happens to the request and to the robots when
      the link with Earth is unavailable, for example around solar conjunction?
  - id: mars_weather
    trigger: always
    applies_if: {states: [comm_blackout]}
    text: >-
      Which Martian weather can ground the drone or endanger it in flight, and does the
      model know when it happens?
  - id: mars_power
    trigger: always
    applies_if: {states: [dust_storm]}
    text: >-
      Dust settles on the rover's solar panels and storms shorten its days. What if the
      rover's energy is low when {robot} plans a drive?
  - id: mars_terrain
    trigger: always
    applies_if: {states: [battery_low]}
    text: >-
      What can the terrain between the base and the site do to the rover, and how does the
      route matter?
  - id: mars_time_delay
    trigger: always
    applies_if: {states: [route]}
    text: >-
      A plan approved on Earth rests on telemetry that is minutes to hours old by the time
      it runs. What if the site has changed since the plan was made?
  - id: mars_drill_health
    trigger: always
    applies_if: {states: [plan_stale]}
    text: >-
      What if the drill itself reports a fault before or during drilling?
  - id: mars_two_robots
    trigger: always
    applies_if: {states: [drill_fault]}
    text: >-
      Two robots share the site. Can the drone and the rover endanger each other, for
      example while the drill is working?
  - id: mars_autonomy_limits
    trigger: always
    applies_if: {states: [mission_loss]}
    text: >-
      With a plan uploaded before a blackout and on-board checks, how far may {robot} go on
      its own before Earth must be asked again? Record what is left to the people on Earth.
  - id: mars_hazard_table
    trigger: always
    applies_if: {states: [activity_log_downlinked]}
    text: >-
      Which of the hazards found so far belong in the mission's hazard table, with which
      likelihood, consequence and mitigation?
