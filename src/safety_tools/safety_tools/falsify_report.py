"""What `hrrt falsify` writes into OUT, from the searches in OUT/study.db.

* falsify.json: per search (optuna, random), its settings and seed, every simulation's
  parameters, robustness per property and objective (or its error and log), a summary, and the
  clusters of its violations;
* violations/<search>-<trial>.json: each violation as a replayable scenario;
* falsify.png: the best robustness against simulations spent, every search of OUT on one plot;
* falsify.md: the same in words;
* proposals.json (with --propose): each cluster as a proposed hazard of the environment's
  knowledge, with its provenance and the fix it is routed to (`route`): the detector (a hazard
  that held was never raised: a blind spot), the knowledge (raised, but the RMAUM decided
  otherwise than the policy prescribes) or the executor (raised and rightly decided, and still
  violated). Only the knowledge's findings go through `hrrt knowledge-extend`.

Clusters come from a small decision tree (sklearn) that separates the violating simulations
from the others over the normalised parameters: each leaf that holds violations is a parameter
region, described by the tree's bounds (within the searched space) and by the span of its
violations. A region found from a few dozen simulations is a hypothesis, not a boundary.
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Sequence

from safety_tools.falsify import FORMAT, Dimension, _dimension

TREE_DEPTH = 3
#: fewer violations than this are reported by their span: a tree would split on noise
MIN_TREE_VIOLATIONS = 3
#: the knowledge hazard whose consequence a violation of a property threatens
PROPERTY_HAZARD = 'human_enters_workspace'


def _space(settings: dict) -> list[Dimension]:
    return [_dimension(name, spec) for name, spec in settings['space'].items()]


def simulations(study) -> list[dict]:
    """Return every simulation of `study` that spent budget, in the order it was asked."""
    from safety_tools.falsify import finished

    rows = []
    for t in sorted(finished(study), key=lambda t: t.number):
        a = t.user_attrs
        row = {'trial': t.number, 'values': a.get('values', t.params)}
        if 'error' in a:
            row.update(error=a['error'], log=a.get('log', ''))
        else:
            props = a['robustness']
            row.update(objective=round(min(props.values()), 6),
                       robustness={k: round(v, 6) for k, v in props.items()},
                       violated=sorted(k for k, v in props.items() if v < 0),
                       cpu_s=a.get('cpu_s'), wall_s=a.get('wall_s'), host=a.get('host'),
                       info=a.get('info', {}))
        rows.append(row)
    return rows


def _features(space: Sequence[Dimension], rows: Sequence[dict]):
    """Return the normalised feature matrix of `rows` and each column's (dimension, choice)."""
    import numpy as np

    columns = []
    for d in space:
        if d.numeric and d.high > d.low:
            columns.append((d, None))
        elif not d.numeric and len(d.choices) > 1:
            columns.extend((d, c) for c in d.choices)
    x = np.zeros((len(rows), len(columns)))
    for i, row in enumerate(rows):
        for j, (d, choice) in enumerate(columns):
            v = row['values'][d.name]
            x[i, j] = (float(v) - d.low) / (d.high - d.low) if choice is None \
                else float(v == choice)
    return x, columns


def clusters(space: Sequence[Dimension], rows: Sequence[dict]) -> list[dict]:
    """Return the regions of the parameter space where the simulations in `rows` violated."""
    import numpy as np
    from sklearn.tree import DecisionTreeClassifier

    rows = [r for r in rows if 'objective' in r]
    violated = np.array([r['objective'] < 0 for r in rows])
    if not violated.any():
        return []
    x, columns = _features(space, rows)
    boxes: dict[int, dict] = {}
    bounded = bool(MIN_TREE_VIOLATIONS <= violated.sum() < len(rows)) and bool(columns)
    if not bounded:  # too few violations (or no others) to draw a boundary from
        leaves = np.zeros(len(rows), dtype=int)
        boxes[0] = {}
    else:
        tree = DecisionTreeClassifier(max_depth=TREE_DEPTH, min_samples_leaf=max(
            2, len(rows) // 20), random_state=0).fit(x, violated)
        leaves = tree.apply(x)
        t = tree.tree_

        def walk(node, bounds):
            if t.children_left[node] < 0:
                boxes[node] = bounds
                return
            j, cut = t.feature[node], float(t.threshold[node])
            walk(t.children_left[node], {**bounds, j: (bounds.get(j, (0.0, 1.0))[0],
                                                       min(bounds.get(j, (0.0, 1.0))[1], cut))})
            walk(t.children_right[node], {**bounds, j: (max(bounds.get(j, (0.0, 1.0))[0], cut),
                                                        bounds.get(j, (0.0, 1.0))[1])})
        walk(0, {})
    found = []
    for leaf in sorted(set(leaves[violated].tolist())):
        members = [r for r, lf in zip(rows, leaves) if lf == leaf]
        bad = [r for r in members if r['objective'] < 0]
        region = {}
        for d in space:
            if d.numeric:
                lo, hi = d.low, d.high
                for j, (cd, _) in enumerate(columns):
                    if cd is d and j in boxes[leaf]:
                        blo, bhi = boxes[leaf][j]
                        lo, hi = d.low + blo * (d.high - d.low), d.low + bhi * (d.high - d.low)
                region[d.name] = [round(lo, 4), round(hi, 4)]
            else:
                keep = []
                for c in d.choices:
                    ok = True
                    for j, (cd, choice) in enumerate(columns):
                        if cd is d and j in boxes[leaf]:
                            blo, bhi = boxes[leaf][j]
                            v = float(c == choice)
                            ok &= blo <= v <= bhi
                    if ok:
                        keep.append(c)
                region[d.name] = keep
        span = {}
        for d in space:
            vals = [r['values'][d.name] for r in bad]
            span[d.name] = ([round(min(map(float, vals)), 4), round(max(map(float, vals)), 4)]
                            if d.numeric else sorted(set(map(str, vals))))
        props = sorted({p for r in bad for p in r['violated']})
        found.append({'region': region, 'bounded': bounded, 'violations_span': span,
                      'properties': props,
                      'violations': len(bad), 'simulations': len(members),
                      'violation_rate': round(len(bad) / len(members), 3),
                      'lowest_robustness': min(r['objective'] for r in bad),
                      'trials': [r['trial'] for r in bad]})
    found.sort(key=lambda c: c['lowest_robustness'])
    for i, c in enumerate(found):
        c['name'] = f'region_{i + 1}'
    return found


def describe_region(space: Sequence[Dimension], region: dict) -> str:
    """Return a region as text, naming only the dimensions it narrows."""
    parts = []
    for d in space:
        r = region[d.name]
        if d.numeric and (r[0] > d.low or r[1] < d.high):
            parts.append(f'{d.name} in [{r[0]:g}, {r[1]:g}]{" " + d.unit if d.unit else ""}')
        elif not d.numeric and len(r) < len(d.choices):
            parts.append(f'{d.name} in {{{", ".join(map(str, r))}}}')
    return ', '.join(parts) or 'the whole searched space'


def describe_cluster(space: Sequence[Dimension], cluster: dict) -> str:
    """Return a cluster as text: its region, or, where too few violations bound none, the span
    of its violations."""
    if cluster.get('bounded', True):
        return describe_region(space, cluster['region'])
    return (f'too few violations ({cluster["violations"]}) to bound a region; they lie at '
            f'{describe_region(space, cluster["violations_span"])}')


def summary(rows: Sequence[dict], budget: int) -> dict:
    ok = [r for r in rows if 'objective' in r]
    bad = [r for r in ok if r['objective'] < 0]
    distinct = {tuple((k, round(v, 3) if isinstance(v, float) else v)
                      for k, v in sorted(r['values'].items())) for r in bad}
    lowest = min(ok, key=lambda r: r['objective'], default=None)
    first = next((i + 1 for i, r in enumerate(rows) if r.get('objective', 0) < 0), None)
    cpu = [r['cpu_s'] for r in ok if r.get('cpu_s') is not None]
    return {'simulations': len(rows), 'budget': budget, 'finished': len(rows) >= budget,
            'errors': len(rows) - len(ok), 'violations': len(bad),
            'distinct_violations': len(distinct),
            'violated_kinds': sorted({f'{r["values"].get("scenario")}: {p}'
                                      for r in bad for p in r['violated']}),
            'lowest_robustness': lowest['objective'] if lowest else None,
            'lowest_values': lowest['values'] if lowest else None,
            'first_violation_at': first,
            'cpu_s_per_simulation': round(sum(cpu) / len(cpu), 3) if cpu else None}


def replay(env: str, seed: int, values: dict) -> dict:
    """Return the full-graph replay of a simulation: its launch line and what it lacks."""
    from safety_tools.falsify_confirm import FIXED_ARGS, launch_args
    from safety_tools.trials import LAUNCH_FILES

    # what the fast loop also does: lighting and objects by seed where unset, depth on
    fixed = [a for a in FIXED_ARGS if not a.startswith('wait_for_evaluators')]
    args = [*launch_args(values['scenario'], seed, values), *fixed]
    return {'command': ' '.join(['ros2 launch safety_bringup', LAUNCH_FILES[env], *args]),
            'note': '`hrrt trials` does not replay scenario parameters: run this launch line '
                    '(after `source scripts/env.sh`) to replay the scenario on the full graph'}


def _studies(out: Path) -> list:
    import optuna

    path = out / 'study.db'
    if not path.exists():
        return []
    storage = f'sqlite:///{path.resolve()}'
    names = [s.study_name for s in optuna.get_all_study_summaries(storage)]
    order = {'optuna': 0, 'random': 1}
    return [optuna.load_study(study_name=n, storage=storage)
            for n in sorted(names, key=lambda n: order.get(n, 2))]


def runs(out: Path) -> dict[str, dict]:
    """Return every search of OUT: settings, simulations, summary, clusters, confirmations."""
    found = {}
    for study in _studies(out):
        settings = study.user_attrs.get('settings')
        if not settings:
            continue
        rows = simulations(study)
        space = _space(settings)
        found[study.study_name] = {
            'settings': settings, 'summary': summary(rows, settings['budget']),
            'clusters': clusters(space, rows),
            'confirmations': study.user_attrs.get('confirmations'), 'simulations': rows}
    return found


def write_json(out: Path, env: str, found: dict | None = None) -> dict:
    """Write OUT/falsify.json from the studies (also mid-run); return what it holds."""
    found = runs(out) if found is None else found
    data = {'format': FORMAT, 'environment': env,
            'objective': 'the smallest STL robustness over the properties (negative: '
                         'violated); each simulation keeps every property\'s value',
            'simulator': 'the ROS-free fast loop (safety_tools.fastloop): a violation is a '
                         'candidate until confirmed on the full graph',
            'searches': found}
    tmp = out / 'falsify.json.tmp'
    tmp.write_text(json.dumps(data, indent=1) + '\n')
    tmp.replace(out / 'falsify.json')
    return data


def plot(out: Path, env: str, found: dict) -> Path:
    """Plot the best robustness against simulations spent for every search of OUT."""
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=110)
    for name, run in found.items():
        best, xs, ys = math.inf, [], []
        for i, r in enumerate(run['simulations'], start=1):
            if 'objective' in r:
                best = min(best, r['objective'])
            if math.isfinite(best):
                xs.append(i)
                ys.append(best)
        s = run['summary']
        label = (f'{name} ({run["settings"]["sampler"]}): {s["violations"]} violations in '
                 f'{s["simulations"]}')
        ax.step(xs, ys, where='post', label=label)
    ax.axhline(0.0, color='grey', lw=0.8, ls='--')
    ax.set_xlabel('simulations spent')
    ax.set_ylabel('best robustness so far (min over properties)')
    ax.set_title(f'falsification, {env}: search against random')
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = out / 'falsify.png'
    fig.savefig(path)
    plt.close(fig)
    return path


def markdown(env: str, found: dict) -> str:
    lines = [f'# Falsification: {env}', '',
             'Objective: the smallest STL robustness over the properties (negative: violated), '
             'measured in the fast loop.', '',
             '| search | sampler | seed | simulations | errors | violations | distinct | '
             'regions | lowest robustness | first violation at |', '|' + '---|' * 10]
    for name, run in found.items():
        s, st = run['summary'], run['settings']
        low = 'n/a' if s['lowest_robustness'] is None else f'{s["lowest_robustness"]:.4g}'
        lines.append(f'| {name} | {st["sampler"]} | {st["seed"]} | {s["simulations"]}/'
                     f'{s["budget"]} | {s["errors"]} | {s["violations"]} | '
                     f'{s["distinct_violations"]} | {len(run["clusters"])} | {low} | '
                     f'{s["first_violation_at"] or "none"} |')
    for name, run in found.items():
        space = _space(run['settings'])
        lines += ['', f'## {name}: regions of violations', '']
        if not run['clusters']:
            lines.append('No violation.')
        for c in run['clusters']:
            lines.append(f'- {c["name"]}: {describe_cluster(space, c)}: '
                         f'{c["violations"]} of {c["simulations"]} simulations violate '
                         f'({", ".join(c["properties"])}), lowest robustness '
                         f'{c["lowest_robustness"]:.4g}')
        conf = run.get('confirmations')
        if conf:
            lines += ['', f'### {name}: confirmations on the full graph', '',
                      conf.get('note', '')]
            for c in conf.get('results', []):
                lines.append(f'- trial {c["trial"]}: {c["status"]}')
    return '\n'.join(lines) + '\n'


def write_violations(out: Path, env: str, found: dict) -> int:
    folder = out / 'violations'
    folder.mkdir(exist_ok=True)
    for old in folder.glob('*.json'):  # a search of OUT may run beside another: no rmtree
        old.unlink(missing_ok=True)
    count = 0
    for name, run in found.items():
        seed = run['settings']['seed']
        region_of = {t: c['name'] for c in run['clusters'] for t in c['trials']}
        for r in run['simulations']:
            if r.get('objective', 0) >= 0:
                continue
            record = {'environment': env, 'search': name, 'trial': r['trial'],
                      'scenario': r['values']['scenario'], 'seed': seed,
                      'values': r['values'], 'robustness': r['robustness'],
                      'objective': r['objective'], 'violated': r['violated'],
                      'region': region_of.get(r['trial']), 'replay': replay(env, seed,
                                                                            r['values'])}
            (folder / f'{name}-{r["trial"]:04d}.json').write_text(
                json.dumps(record, indent=1) + '\n')
            count += 1
    return count


DETECTOR, KNOWLEDGE, EXECUTOR, UNKNOWN = 'detector', 'knowledge', 'executor', 'unknown'


def route_simulation(info: dict) -> tuple[str, str]:
    """Return the fix a violating fast-loop simulation needs, and why, from what happened in it:

    * `detector`: a hazard held in the simulator's truth and the detector never raised it (a
      blind spot: retraining the RMAUM cannot fix it);
    * `knowledge`: every hazard was raised, and the RMAUM never decided the mitigation the
      policy prescribes (the hazard knowledge, or the RMAUM trained on it);
    * `executor`: raised and rightly decided, and a property was violated all the same (the
      executor's mitigation, or how fast it came);
    * `unknown`: the record predates the detector's and the RMAUM's first times.
    """
    if 'first_raised' not in info or 'first_decided' not in info:
        return UNKNOWN, 'the simulation recorded no detector or RMAUM times'
    truth = info.get('first_truth', {})
    missed = sorted(set(info.get('hazards', ())) - set(info['first_raised']))
    if missed:
        held = ', '.join(f'{h} (from {truth[h]:.2f} s)' if h in truth else h for h in missed)
        return DETECTOR, f'the detector never raised {held}'
    expected = (info.get('verdict') or {}).get('expected_mitigation')
    if expected and expected not in info['first_decided']:
        decided = ', '.join(sorted(info['first_decided'])) or 'nothing'
        return KNOWLEDGE, (f'the RMAUM decided {decided}, never {expected}, which the policy '
                           'prescribes for the hazards that held')
    raised = ', '.join(f'{h} at {t:.2f} s' for h, t in sorted(info['first_raised'].items(),
                                                             key=lambda kv: kv[1]))
    when = (f'; {expected} decided at {info["first_decided"][expected]:.2f} s'
            if expected in info['first_decided'] else '')
    return EXECUTOR, f'raised {raised or "nothing"}{when}, and still violated'


def route_cluster(rows: Sequence[dict]) -> dict:
    """Return the fix most of a cluster's simulations need, with the count of every route."""
    counts: dict[str, int] = {}
    reasons: dict[str, str] = {}
    for r in rows:
        fix, why = route_simulation(r.get('info') or {})
        counts[fix] = counts.get(fix, 0) + 1
        reasons.setdefault(fix, f'trial {r["trial"]}: {why}')
    fix = max(counts, key=lambda k: (counts[k], k != UNKNOWN))
    return {'fix': fix, 'counts': counts, 'why': reasons[fix]}


def proposals(env: str, found: dict) -> dict:
    """Return each region of violations as a proposed hazard in the knowledge format, checked
    by loading the environment's knowledge extended with it."""
    from hrrt.knowledge import knowledge_from_dict, load_environment

    knowledge = load_environment(env)
    base = knowledge.hazard(PROPERTY_HAZARD)
    proposed = []
    for name, run in found.items():
        space = _space(run['settings'])
        seed = run['settings']['seed']
        rows = {r['trial']: r for r in run['simulations']}
        for c in run['clusters']:
            where = describe_cluster(space, c)
            # likelihood from how much of the searched space the region covers, times how
            # often it violated there (1: rare ... 5: most of the space violates)
            share = 1.0
            for d in space:
                r = c['region'][d.name]
                share *= ((r[1] - r[0]) / (d.high - d.low) if d.numeric and d.high > d.low
                          else len(r) / len(d.choices) if not d.numeric else 1.0)
            likelihood = max(1, min(5, 1 + round(4 * share * c['violation_rate'])))
            hazard = {'name': f'falsified_{name}_{c["name"]}', 'label':
                      f'Fast loop violates {", ".join(c["properties"])} where {where}',
                      'likelihood': likelihood, 'consequence': base.consequence,
                      'consequence_states': list(base.consequence_states),
                      'mitigation': knowledge.least_autonomous().name,
                      'source': f'falsified by hrrt falsify ({name} search, seed {seed}): '
                                f'{c["violations"]} fast-loop violations, lowest robustness '
                                f'{c["lowest_robustness"]:.4g}; unconfirmed on the full graph '
                                'unless its confirmations say so'}
            proposed.append({
                'hazard': hazard,
                'route': route_cluster([rows[t] for t in c['trials']]),
                'assumption': (f'{base.mitigation} keeps {", ".join(c["properties"])} only '
                               f'outside {where}' if c.get('bounded', True) else
                               f'{base.mitigation} keeps {", ".join(c["properties"])} except '
                               'at the scenarios of this provenance'),
                'provenance': {'search': name, 'seed': seed, 'region': c['region'],
                               'scenarios': [{'trial': t, 'values': rows[t]['values'],
                                              'robustness': rows[t]['robustness']}
                                             for t in c['trials']]}})
    data = knowledge.to_dict()
    data['hazards'] = data['hazards'] + [p['hazard'] for p in proposed]
    knowledge_from_dict(data, origin=f'{env} knowledge with the proposals')  # raises if invalid
    return {'format': 'hrrt-knowledge-proposals/1', 'environment': env,
            'note': 'proposed hazards in the knowledge format of '
                    'src/hrrt/hrrt/environments/<env>.yaml, each routed to its fix; the '
                    'knowledge files are not changed: review the proposals routed to the '
                    'knowledge with `hrrt knowledge-extend --from proposals.json`, which adds '
                    'those a person approves', 'proposals': proposed}


def write_report(out: Path, env: str, propose: bool = False) -> dict:
    """Write falsify.json, violations/, falsify.png, falsify.md (and proposals.json)."""
    found = runs(out)
    data = write_json(out, env, found)
    write_violations(out, env, found)
    plot(out, env, found)
    (out / 'falsify.md').write_text(markdown(env, found))
    if propose:
        (out / 'proposals.json').write_text(json.dumps(proposals(env, found), indent=1) + '\n')
    return data


def headline(data: dict) -> str:
    """Return one line per search: violations, regions, lowest robustness."""
    lines = []
    for name, run in data['searches'].items():
        s = run['summary']
        low = 'n/a' if s['lowest_robustness'] is None else f'{s["lowest_robustness"]:.4g}'
        lines.append(f'{name}: {s["violations"]} violations ({s["distinct_violations"]} '
                     f'distinct, {len(run["clusters"])} regions) in {s["simulations"]} '
                     f'simulations, {s["errors"]} errors; lowest robustness {low}')
    return '\n'.join(lines)
