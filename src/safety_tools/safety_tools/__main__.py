"""`python -m safety_tools bag|operator ...`: the same verbs as `hrrt bag` and `hrrt operator`."""
from __future__ import annotations

import argparse
import sys

from safety_tools.bag import BagError
from safety_tools.commands import (add_bag_arguments, add_trials_arguments, run_bag,
                                   run_operator, run_trials_command)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog='python -m safety_tools', description=__doc__)
    verbs = parser.add_subparsers(dest='verb', required=True, metavar='bag|operator|trials')
    add_bag_arguments(verbs.add_parser('bag', help='record, play or inspect rosbag2 bags'))
    verbs.add_parser('operator', help='answer the robot\'s requests from a terminal')
    add_trials_arguments(verbs.add_parser('trials', help='randomised headless trials of the '
                                                         'full graph'))
    args = parser.parse_args(argv)
    run = {'bag': run_bag, 'operator': run_operator, 'trials': run_trials_command}[args.verb]
    try:
        return run(args)
    except (BagError, ValueError) as e:
        print(f'error: {e}', file=sys.stderr)
        return 2


if __name__ == '__main__':
    sys.exit(main())
