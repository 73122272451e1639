"""Parameters of the safety tools' nodes, declared once; config/*.yaml mirrors them."""
from safety_common.parameters import ParamSpec

from safety_tools.relay import MAX_DELAY

RELAY_NODE_NAME = 'relay'

RELAY_QOS = ('latched', 'event_stream', 'sensor_data', 'command')  # safety_common.qos profiles

RELAY_PARAMETERS = (
    ParamSpec('topic_type', 'safety_interfaces/msg/HazardArray',
              'Message type of the relayed topic (package/msg/Type); the relay subscribes to '
              '`in` and publishes on `out` (remap both).', read_only=True),
    ParamSpec('qos', 'latched', 'QoS profile of both sides, by its name in safety_common.qos.',
              read_only=True, choices=RELAY_QOS),
    ParamSpec('delay_min', 0.0, 'Shortest delay of a forwarded message (s, node clock).',
              minimum=0.0, maximum=MAX_DELAY),
    ParamSpec('delay_max', 0.0,
              'Longest delay of a forwarded message (s, node clock); each delay is drawn '
              'uniformly between delay_min and delay_max.', minimum=0.0, maximum=MAX_DELAY),
    ParamSpec('loss', 0.0, 'Probability that a message is dropped.', minimum=0.0, maximum=1.0),
    ParamSpec('seed', 0, 'Seed of the drop and delay draws: the same seed, the same fates.',
              minimum=0, maximum=2**31 - 1),
    ParamSpec('reorder', False,
              'Let a message with a short delay overtake one with a long delay (false: keep '
              'the order, as DDS does for one writer).'),
    ParamSpec('flood_rate', 0.0,
              'Repeat the latest forwarded message this many times per wall second (0: off), '
              'like a babbling publisher.', minimum=0.0, maximum=10000.0),
    ParamSpec('max_pending', 1000,
              'Messages that may wait for their release; more are dropped and counted.',
              minimum=1, maximum=100000, read_only=True),
    ParamSpec('release_period', 0.01,
              'Seconds (node clock) between checks for due messages: the delay resolution.',
              minimum=0.001, maximum=0.1, read_only=True),
    ParamSpec('stats_period', 1.0,
              'Wall seconds between the counts on /diagnostics ("relay: <node name>").',
              minimum=0.1, maximum=60.0, read_only=True),
)
