"""The risk mitigator's parameters, declared once; config/risk_mitigator.yaml mirrors them."""
from safety_common.parameters import ParamSpec

NODE_NAME = 'risk_mitigator'

PARAMETERS = (
    ParamSpec('environment', 'lunar_habitat',
              'Environment whose RMAUM decides (lunar_habitat or household).', read_only=True),
    ParamSpec('model_path', '',
              'Path of the RMAUM JSON; empty selects the installed models/<environment>.json. '
              'Changing it reloads the model; the old one stays in use unless the new one '
              'validates.'),
    ParamSpec('risk_threshold', -1.0,
              'Threshold R* on the total risk; negative selects the model default (the risk '
              'of the least consequential hazard).', minimum=-1.0, maximum=1.0),
    ParamSpec('autostart', True,
              'Configure and activate on start-up (otherwise wait for lifecycle transitions).',
              read_only=True),
    ParamSpec('input_timeout', 0.3,
              'Seconds (node clock; sim time in simulation) after which missing hazard input '
              'makes the decision a fail-safe hold.', minimum=0.05, maximum=10.0),
    ParamSpec('hazard_publishers', ['*'],
              'Nodes that may publish hazards: node names, /namespace/names or fnmatch '
              'patterns. Another publisher on the topic, or two under one name, is an '
              'impostor: the decision is a fail-safe hold naming it until it is gone. '
              "['*'] allows any node and watches nothing; the launch files name the detector.",
              read_only=True),
)
