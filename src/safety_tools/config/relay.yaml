# Parameters of relay_node; the defaults in safety_tools/parameters.py are the same.
# A relay launched under another name (relay_hazards, ...) takes them as overrides.
relay:
  ros__parameters:
    topic_type: safety_interfaces/msg/HazardArray
    qos: latched
    delay_min: 0.0
    delay_max: 0.0
    loss: 0.0
    seed: 0
    reorder: false
    flood_rate: 0.0
    max_pending: 1000
    release_period: 0.01
    stats_period: 1.0
