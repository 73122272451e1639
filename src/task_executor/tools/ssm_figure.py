"""Draw the speed scale that speed and separation monitoring allows against the person's distance.

    source scripts/env.sh && python src/task_executor/tools/ssm_figure.py [--out docs/assets/ssm_speed_scale.png]

For iMETRO and Valkyrie, with the terms of their executor configs (config/task_executor.yaml
and the robot's overrides), through the monitor itself (`SeparationMonitor`: a person standing
at each distance, read at 10 Hz until the verdict settles), so the figure is the core's
behaviour, not a copy of its formula. The person's speed is ISO 13855's (1.6 m/s, 2.0 m/s
within 0.5 m) unless they approach faster.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import yaml

PACKAGE = Path(__file__).resolve().parents[1]
ROOT = PACKAGE.parents[1]
sys.path[:0] = [str(PACKAGE), str(ROOT / 'src/safety_common')]

from task_executor.parameters import SEPARATION_OWN, SEPARATION_PREFIX  # noqa: E402
from task_executor.separation import (SEPARATION_PARAMETERS, SeparationMonitor,  # noqa: E402
                                      SeparationParameters)

CONFIG = PACKAGE / 'config'
ROBOTS = {'iMETRO': 'task_executor_imetro.yaml', 'Valkyrie': 'task_executor_valkyrie.yaml'}


def robot_parameters(override: str) -> SeparationParameters:
    """Return the monitoring's terms of a robot: the defaults file, then its overrides."""
    values = {}
    for name in ('task_executor.yaml', override):
        data = yaml.safe_load((CONFIG / name).read_text(encoding='utf-8'))
        values.update(data['task_executor']['ros__parameters'])
    return SeparationParameters(**{
        p.name: values[p.name if p.name in SEPARATION_OWN else SEPARATION_PREFIX + p.name]
        for p in SEPARATION_PARAMETERS})


def scale_at(params: SeparationParameters, distance: float) -> float:
    """Return the monitor's speed scale for a person standing at `distance` (m)."""
    monitor = SeparationMonitor(params)
    t = 0.0
    for _ in range(params.confirm_window + 2):  # past an appearance inside S_p
        monitor.observe(t, distance)
        result = monitor.assess(t + 0.01)
        t += 0.1
    return result.speed_scale


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--out', default=str(ROOT / 'docs/assets/ssm_speed_scale.png'),
                        help='PNG to write (default: %(default)s)')
    args = parser.parse_args(argv)
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    distances = np.linspace(0.0, 4.0, 401)
    fig, ax = plt.subplots(figsize=(7.0, 4.2), dpi=120)
    for (robot, override), colour in zip(ROBOTS.items(), ('tab:blue', 'tab:orange')):
        params = robot_parameters(override)
        scales = [scale_at(params, d) for d in distances]
        standing = params.protective_distance(0.0, params.human_speed)
        full = params.protective_distance(params.full_speed, params.human_speed)
        ax.plot(distances, np.asarray(scales) * 100.0, color=colour,
                label=f'{robot}: stop within {standing:.2f} m, full speed beyond {full:.2f} m '
                      f'(T_r {params.reaction_time:.3f} s, T_s {params.stopping_time:.3f} s, '
                      f'Z_d {params.detector_error:.3f} m)')
        ax.axvline(standing, color=colour, lw=0.6, ls=':')
        ax.axvline(full, color=colour, lw=0.6, ls='--')
        print(f'{robot}: S_p standing {standing:.3f} m, at full speed '
              f'({params.full_speed:g} m/s) {full:.3f} m')
    ax.set_xlabel("person's smallest distance to the robot (m)")
    ax.set_ylabel('speed allowed (% of full speed)')
    ax.set_ylim(-3, 103)
    ax.set_xlim(distances[0], distances[-1])
    ax.grid(alpha=0.3)
    ax.legend(loc='upper center', bbox_to_anchor=(0.5, -0.2), fontsize=7, frameon=False)
    ax.set_title('Speed and separation monitoring, a person standing (v_h per ISO 13855)',
                 fontsize=9)
    fig.tight_layout()
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out)
    print(f'wrote {args.out}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
