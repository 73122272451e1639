"""`python -m safety_tools bag|operator ...`: the same verbs as `hrrt bag` and `hrrt operator`."""
from __future__ import annotations

import argparse
import sys

from safety_tools.bag import BagError
from safety_tools.commands import add_bag_arguments, run_bag, run_operator


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog='python -m safety_tools', description=__doc__)
    verbs = parser.add_subparsers(dest='verb', required=True, metavar='bag|operator')
    add_bag_arguments(verbs.add_parser('bag', help='record, play or inspect rosbag2 bags'))
    verbs.add_parser('operator', help='answer the robot\'s requests from a terminal')
    args = parser.parse_args(argv)
    try:
        return run_bag(args) if args.verb == 'bag' else run_operator(args)
    except BagError as e:
        print(f'error: {e}', file=sys.stderr)
        return 2


if __name__ == '__main__':
    sys.exit(main())
