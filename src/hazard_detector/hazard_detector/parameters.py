"""The hazard detector's parameters, declared once; config/hazard_detector.yaml mirrors them."""
from safety_common.parameters import ParamSpec

NODE_NAME = 'hazard_detector'

PARAMETERS = (
    ParamSpec('environment', 'lunar_habitat',
              'Environment whose hazard table and colour configuration are used '
              '(lunar_habitat or household).', read_only=True),
    ParamSpec('colour_config', '',
              'Path of the colour/rule configuration YAML; empty selects the installed '
              'config/colours_<environment>.yaml.', read_only=True),
    ParamSpec('confirm_window', 3, 'Frames in the k-of-n confirmation window.',
              minimum=1, maximum=30),
    ParamSpec('confirm_k_on', 2, 'Frames of the window that must show a hazard to raise it.',
              minimum=1, maximum=30),
    ParamSpec('confirm_k_off', 0,
              'A raised hazard clears only when at most this many frames of the window show it.',
              minimum=0, maximum=29),
)
