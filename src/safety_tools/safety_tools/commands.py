"""The `hrrt bag` and `hrrt operator` verbs (they need the ROS workspace sourced)."""
from __future__ import annotations

import argparse
import signal
import sys


def add_bag_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the `record`, `play` and `info` sub-verbs of `hrrt bag` to `parser`."""
    sub = parser.add_subparsers(dest='bag_verb', metavar='record|play|info', required=True)
    rec = sub.add_parser('record', help='record topics of a running graph into a rosbag2 '
                                        'MCAP bag (zstd per message)')
    rec.add_argument('--out', required=True, help='new folder for the bag')
    rec.add_argument('--duration', type=float, default=None,
                     help='stop after this many wall seconds (default: Ctrl-C)')
    rec.add_argument('topics', nargs='+', help='topics to record, e.g. /clock /camera/image_raw')
    ply = sub.add_parser('play', help='publish a bag into a live graph with its original timing '
                                      '(its /clock drives nodes on sim time)')
    ply.add_argument('bag', help='bag folder')
    ply.add_argument('--rate', type=float, default=1.0, help='playback speed factor (default 1)')
    inf = sub.add_parser('info', help='topics, types, counts and duration of a bag')
    inf.add_argument('bag', help='bag folder')


def run_bag(args: argparse.Namespace) -> int:
    """Run `hrrt bag record|play|info`."""
    from safety_tools.bag import play, read_info, record

    if args.bag_verb == 'info':
        info = read_info(args.bag)
        print(f'bag        {info.path}\nstorage    {info.storage} (metadata version '
              f'{info.version}), compression {info.compression}\nduration   '
              f'{info.duration:.2f} s')
        for t in info.topics:
            print(f'  {t.name:34} {t.msgtype:40} {t.count:6d} msgs')
        return 0
    import rclpy

    rclpy.init()
    node = rclpy.create_node('hrrt_bag')
    stop = {'flag': False}
    signal.signal(signal.SIGINT, lambda *_: stop.update(flag=True))
    try:
        if args.bag_verb == 'record':
            counts = record(node, args.out, args.topics, args.duration,
                            should_stop=lambda: stop['flag'])
            print(f'wrote {sum(counts.values())} messages to {args.out}')
        else:
            play(node, args.bag, args.rate, should_stop=lambda: stop['flag'])
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


def run_operator(args: argparse.Namespace) -> int:
    """Run `hrrt operator`."""
    from safety_tools.operator_console import run

    return run(sys.stdin, sys.stdout)


def add_trials_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the options of `hrrt trials` to `parser`."""
    parser.add_argument('--env', default='lunar_habitat', choices=('lunar_habitat', 'household'),
                        help='environment (robot): lunar_habitat (iMETRO) or household (Valkyrie)')
    parser.add_argument('--n', type=int, default=20, help='number of trials')
    parser.add_argument('--seed', type=int, default=0, help='seed of scenarios and lighting')
    parser.add_argument('--seed-use', default='tuning', choices=('tuning', 'headline'),
                        help='what --seed is for, recorded in trials.json: headline (chosen and '
                             'written down before the run, never tuned on: its rates are the '
                             'estimate) or tuning (default: seeds tried while changing the '
                             'graph; a pass on them is a regression result)')
    parser.add_argument('--lighting', default='0.2:2.0',
                        help='light intensity range LO:HI within 0.2:2.0 (tint and direction '
                             'are always randomised by seed)')
    parser.add_argument('--appearance', default='default',
                        choices=('default', 'random', 'white_eva', 'blue_shirt'),
                        help="how the people look: default (the scenes' orange), random (each "
                             "trial's look drawn from its seed: any colour, pattern, size, a "
                             'white EVA suit), white_eva or blue_shirt')
    parser.add_argument('--depth', action='store_true',
                        help="run the detector's depth intrusion on the RGB-D streams (sees "
                             'people of any colour); without it, colour detectors only')
    parser.add_argument('--workers', type=int, default=1,
                        help='trials in parallel, each graph in its own ROS domain (one graph '
                             'takes about 1.2 cores: on 2 cores, more make evidence late and '
                             'the executor holds)')
    parser.add_argument('--ray', metavar='ADDRESS', default=None,
                        help='run the trials as Ray tasks: HOST:PORT of a running Ray head '
                             '(`ray start --head`; every machine with the same checkout, '
                             '`make setup` and `source scripts/env.sh`), auto, or local (a Ray '
                             'of this machine); default: processes of this machine')
    parser.add_argument('--cpus-per-trial', type=float, default=2.0,
                        help='with --ray: the CPUs Ray reserves for each trial (default 2: one '
                             'graph keeps about two cores busy)')
    parser.add_argument('--domain-base', type=int, default=60,
                        help='ROS domain of the first trial slot; the slots use DOMAIN_BASE to '
                             'DOMAIN_BASE + workers - 1 (default 60; pick others where another '
                             'graph runs on the machine)')
    parser.add_argument('--rtf', type=float, default=1.0,
                        help='sim real-time factor (above 1 needs spare cores, as --workers)')
    parser.add_argument('--resume', action='store_true',
                        help='keep the finished trials in OUT/trials.json (same --env, --n, '
                             '--seed, --lighting, --appearance and --depth) and run only the rest')
    parser.add_argument('--timeout', type=float, default=120.0,
                        help='wall seconds one trial may take before it counts as failed')
    parser.add_argument('--out', required=True, help='folder for trials.json, trials.md, '
                                                     'signals/<trial>.json and the logs/ of '
                                                     'failed trials')


def run_trials_command(args: argparse.Namespace) -> int:
    """Run `hrrt trials`."""
    from pathlib import Path

    from safety_tools.trials import run_trials

    try:
        lo, hi = (float(v) for v in args.lighting.split(':'))
    except ValueError as e:
        raise ValueError(f'--lighting must be LO:HI, got {args.lighting!r}') from e
    out = Path(args.out)
    summary = run_trials(args.env, args.n, args.seed, (lo, hi), out, args.workers, args.rtf,
                         args.timeout, domain_base=args.domain_base, resume=args.resume,
                         appearance=args.appearance, depth=args.depth, seed_use=args.seed_use,
                         ray=args.ray, cpus_per_trial=args.cpus_per_trial)
    print((out / 'trials.md').read_text())
    overall = summary['overall']
    return 0 if overall['mitigation_success'] == 1.0 and overall['unsafe_events'] == 0 else 1


def add_falsify_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the options of `hrrt falsify` to `parser`."""
    parser.add_argument('--env', default='lunar_habitat', choices=('lunar_habitat', 'household'),
                        help='environment (robot): lunar_habitat (iMETRO) or household (Valkyrie)')
    parser.add_argument('--budget', type=int, required=True,
                        help='number of fast-loop simulations the search may spend')
    parser.add_argument('--search', choices=('random', 'optuna'), default='optuna',
                        help="optuna (the --sampler's search) or random (Optuna's "
                             'RandomSampler on the same space: the baseline); one OUT holds '
                             'both side by side')
    parser.add_argument('--out', required=True,
                        help='folder for study.db, falsify.json, falsify.md, falsify.png and '
                             'violations/')
    parser.add_argument('--ray', metavar='ADDRESS', default=None,
                        help='HOST:PORT of a running Ray head (`ray start --head`); default: a '
                             'local Ray of --workers CPUs')
    parser.add_argument('--workers', type=int, default=1,
                        help='simulations in flight at once (default 1: one core each)')
    parser.add_argument('--resume', action='store_true',
                        help="go on with OUT's search of the same settings (its SQLite study)")
    parser.add_argument('--seed', type=int, default=0,
                        help="the sampler's seed and the fast-loop seed of every simulation "
                             '(what the scenario parameters leave unset)')
    parser.add_argument('--sampler', choices=('tpe', 'cmaes'), default='tpe',
                        help='the sampler of --search optuna (cmaes needs the cmaes package)')
    parser.add_argument('--param', action='append', default=[], metavar='NAME=LO:HI',
                        help='narrow one parameter to LO:HI (or NAME=A,B to some choices, e.g. '
                             'scenario=abort_on_astronaut); repeatable')
    parser.add_argument('--confirm', type=int, default=0, metavar='K',
                        help='rerun the K lowest-robustness violations on the full graph')
    parser.add_argument('--propose', action='store_true',
                        help='write each region of violations as a proposed hazard to '
                             'OUT/proposals.json (the knowledge files are not changed)')
    parser.add_argument('--duration', type=float, default=None, metavar='S',
                        help='cut every simulation at S s of sim time (default: the fast '
                             "loop's own end: the task's end plus 1 s, at most 90 s)")
    parser.add_argument('--domain', type=int, default=130,
                        help='first ROS domain of the worker tasks (worker w uses D + w)')


def run_falsify_command(args: argparse.Namespace) -> int:
    """Run `hrrt falsify`."""
    from pathlib import Path

    from safety_tools.falsify import run_falsify
    from safety_tools.falsify_report import headline

    out = Path(args.out)
    data = run_falsify(args.env, args.budget, args.search, out, address=args.ray,
                       workers=args.workers, resume=args.resume, seed=args.seed,
                       sampler=args.sampler, params=args.param, confirm=args.confirm,
                       propose=args.propose, domain_base=args.domain,
                       duration=args.duration)
    print(headline(data))
    print(f'wrote {out / "falsify.json"}, {out / "falsify.md"}, {out / "falsify.png"} and '
          f'{out / "violations"}/')
    summary = data['searches'][args.search]['summary']
    if summary['errors'] == summary['simulations']:
        print(f'hrrt falsify: every simulation failed (see the errors in {out / "falsify.json"})',
              file=sys.stderr)
        return 1
    return 0
