"""Falsification search over scenario parameters: `hrrt falsify`.

The search looks for scenario parameters (the person's entry, path, speed, lighting, ...: the
environment's `safety_tools.scenario.SEARCH_SPACE`) under which the safety properties of
`safety_tools.stl` are violated. One simulation is a run of the ROS-free fast loop
(`safety_tools.fastloop.run_scenario`); its objective is the smallest STL robustness over the
properties (negative: violated), which the search minimises. Every property's own robustness is
kept in the trial's user attributes.

Search. Optuna's ask/tell interface with its SQLite storage in OUT/study.db (so an interrupted
search resumes): TPE by default, CMA-ES on request, or Optuna's RandomSampler over the same
space and budget as the baseline. Each search is a study named after it (`optuna` or `random`),
so one OUT can hold a search and its random baseline side by side, and the report compares them.

Engine. Plain Ray tasks, one per simulation, `--workers` in flight; the driver asks Optuna for
a trial whenever a task finishes and tells it the result. Ray Tune with its Optuna searcher is
not used: with ray 2.61 `ray.tune` does not even import without the `ray[tune]` extras (pandas,
pyarrow, fsspec), which this project does not install. Every task runs with
ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST and a ROS_DOMAIN_ID of its own (worker slot w: domain
D + w), which matters for the confirmations that start the full graph. A task that raises or
whose worker process dies is recorded as an error with the tail of its log (its stdout and
stderr, captured at file-descriptor level) and the search goes on.

The fast loop leaves out what the full graph adds (DDS latency, process scheduling, message
loss): a violation it finds is a candidate until `--confirm` reruns it on the full graph.
"""
from __future__ import annotations

import functools
import math
import os
import socket
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Sequence

SEARCHES = ('random', 'optuna')
SAMPLERS = ('tpe', 'cmaes')
#: s the driver waits for a TCP connection to a `--ray` head before it gives up
CONNECT_TIMEOUT = 10.0
DOMAIN_BASE = 130
LOG_TAIL = 2000  # characters of a failed simulation's log kept in falsify.json
FORMAT = 'hrrt-falsify/1'

#: evaluate(env, scenario, seed, values) -> (robustness per property, what happened)
Evaluate = Callable[[str, str, int, dict], tuple[dict[str, float], dict]]


class SimulationError(RuntimeError):
    """A simulation that failed in its worker, with the tail of its log."""

    def __init__(self, message: str, log: str = ''):
        super().__init__(message)
        self.log = log

    def __reduce__(self):
        return SimulationError, (str(self), self.log)


@dataclass(frozen=True)
class Dimension:
    """One searched scenario parameter: a closed range [low, high] or a set of choices."""

    name: str
    low: float | None = None
    high: float | None = None
    choices: tuple | None = None
    unit: str = ''
    meaning: str = ''

    @property
    def numeric(self) -> bool:
        return self.choices is None

    def to_json(self) -> dict:
        if self.numeric:
            return {'low': self.low, 'high': self.high, 'unit': self.unit,
                    'meaning': self.meaning}
        return {'choices': list(self.choices), 'meaning': self.meaning}


def _dimension(name: str, spec: Any) -> Dimension:
    """Read one SEARCH_SPACE entry: a mapping, a (low, high[, unit, meaning]) tuple, a choices
    list, or an object with those attributes."""
    if isinstance(spec, Dimension):
        return spec
    if not isinstance(spec, dict):
        if hasattr(spec, '__dataclass_fields__') or hasattr(spec, '_fields'):
            spec = {k: getattr(spec, k) for k in ('low', 'high', 'choices', 'unit', 'meaning')
                    if hasattr(spec, k)}
        elif isinstance(spec, (list, tuple)) and len(spec) >= 2 and all(
                isinstance(v, (int, float)) and not isinstance(v, bool) for v in spec[:2]):
            spec = dict(zip(('low', 'high', 'unit', 'meaning'), spec))
        elif isinstance(spec, (list, tuple)):
            spec = {'choices': tuple(spec)}
        else:
            raise ValueError(f'search space: cannot read parameter {name!r} from {spec!r}')
    choices = spec.get('choices')
    if choices is not None:
        return Dimension(name, choices=tuple(choices), unit=str(spec.get('unit', '')),
                         meaning=str(spec.get('meaning', '')))
    low, high = float(spec['low']), float(spec['high'])
    return Dimension(name, low, high, unit=str(spec.get('unit', '')),
                     meaning=str(spec.get('meaning', '')))


def search_space(env: str) -> list[Dimension]:
    """Return the searched dimensions of `env`: its scenario, then SEARCH_SPACE's parameters."""
    from safety_tools.scenario import SEARCH_SPACE
    from safety_tools.trials import SCENARIOS

    if env not in SCENARIOS:
        raise ValueError(f'unknown environment {env!r} (have: {", ".join(SCENARIOS)})')
    space = SEARCH_SPACE[env]
    dims = [] if 'scenario' in space else [Dimension(
        'scenario', choices=SCENARIOS[env], meaning="the environment's scripted scenario")]
    return dims + [_dimension(name, spec) for name, spec in space.items()]


def parse_param(text: str) -> tuple[str, tuple]:
    """Parse one --param NAME=LO:HI (a range) or NAME=A,B (choices)."""
    name, sep, value = text.partition('=')
    name = name.strip()
    if not sep or not name or not value.strip():
        raise ValueError(f'--param must be NAME=LO:HI or NAME=CHOICE[,CHOICE...], got {text!r}')
    if ':' in value:
        lo, _, hi = value.partition(':')
        try:
            low, high = float(lo), float(hi)
        except ValueError as e:
            raise ValueError(f'--param {name}: LO:HI must be numbers, got {value!r}') from e
        if not (math.isfinite(low) and math.isfinite(high)):
            raise ValueError(f'--param {name}: LO:HI must be finite, got {value!r}')
        return name, ('range', low, high)
    return name, ('choices', tuple(v.strip() for v in value.split(',') if v.strip()))


def narrow(space: Sequence[Dimension], params: Sequence[str]) -> list[Dimension]:
    """Return `space` with the --param restrictions applied; each must lie inside the space."""
    by_name = {d.name: d for d in space}
    out = dict(by_name)
    for text in params:
        name, spec = parse_param(text)
        if name not in by_name:
            raise ValueError(f'--param: unknown parameter {name!r} (known: '
                             f'{", ".join(by_name)})')
        dim = by_name[name]
        if spec[0] == 'range':
            low, high = spec[1], spec[2]
            if not dim.numeric:
                have = ', '.join(map(str, dim.choices))
                raise ValueError(f'--param {name} takes choices ({have}), not a range')
            if low > high:
                raise ValueError(f'--param {name}: low {low:g} is above high {high:g}')
            if low < dim.low or high > dim.high:
                raise ValueError(f'--param {name}: {low:g}:{high:g} leaves its range '
                                 f'{dim.low:g}:{dim.high:g} {dim.unit}'.rstrip())
            out[name] = Dimension(name, low, high, unit=dim.unit, meaning=dim.meaning)
        else:
            if dim.numeric:
                raise ValueError(f'--param {name} takes a range LO:HI within '
                                 f'{dim.low:g}:{dim.high:g}, got {",".join(spec[1])!r}')
            known = {str(c): c for c in dim.choices}
            bad = [c for c in spec[1] if c not in known]
            if bad or not spec[1]:
                raise ValueError(f'--param {name}: unknown choice {", ".join(bad) or "(none)"} '
                                 f'(have: {", ".join(known)})')
            out[name] = Dimension(name, choices=tuple(known[c] for c in spec[1]),
                                  unit=dim.unit, meaning=dim.meaning)
    return [out[d.name] for d in space]


def _distributions(space: Sequence[Dimension]) -> tuple[dict, dict]:
    """Return Optuna's distributions of the searched dimensions and the fixed values (a range
    or a choice narrowed to one value is not searched)."""
    from optuna.distributions import CategoricalDistribution, FloatDistribution

    dists, fixed = {}, {}
    for d in space:
        if d.numeric and d.low == d.high:
            fixed[d.name] = d.low
        elif d.numeric:
            dists[d.name] = FloatDistribution(d.low, d.high)
        elif len(d.choices) == 1:
            fixed[d.name] = d.choices[0]
        else:
            dists[d.name] = CategoricalDistribution(d.choices)
    return dists, fixed


def make_sampler(search: str, sampler: str, seed: int, workers: int, budget: int = 40):
    """Return the Optuna sampler of `search` (random: RandomSampler; optuna: TPE or CMA-ES)."""
    import optuna

    if search == 'random':
        return optuna.samplers.RandomSampler(seed=seed)
    if sampler == 'tpe':
        # a quarter of the budget (2 to 10) drawn at random before TPE models the rest; with
        # several simulations in flight, the liar keeps TPE from asking the same point twice
        return optuna.samplers.TPESampler(seed=seed, constant_liar=workers > 1,
                                          n_startup_trials=max(2, min(10, budget // 4)))
    try:
        import cmaes  # noqa: F401  (Optuna's CMA-ES needs it)
    except ImportError as e:
        raise ModuleNotFoundError(
            "--sampler cmaes needs the 'cmaes' Python package, which is not installed "
            '(use --sampler tpe, or install cmaes)', name='cmaes') from e
    # categorical parameters (the scenario) are drawn by its independent (random) sampler
    return optuna.samplers.CmaEsSampler(seed=seed, warn_independent_sampling=False)


def simulate(env: str, scenario: str, seed: int, values: dict,
             duration: float | None = None) -> tuple[dict[str, float], dict]:
    """Run one fast-loop simulation (cut at `duration` s of sim time, if given) and return its
    STL robustness per property and what happened."""
    from safety_tools.fastloop import run_scenario
    from safety_tools.stl import robustness

    signals, info = run_scenario(env, scenario, seed, values, duration=duration)
    info = {k: v for k, v in info.items() if k not in ('values', 'launch_arguments')}
    return robustness(signals, env), info


def code_files() -> dict[str, str]:
    """Return the commit of this checkout and a digest of each module a simulation runs."""
    import hashlib

    from safety_tools.trials import code_version

    here = Path(__file__).resolve().parent
    digests = {'commit': code_version()}
    for name in ('fastloop.py', 'stl.py', 'scenario.py'):
        try:
            digests[name] = hashlib.sha1((here / name).read_bytes()).hexdigest()[:12]
        except OSError:
            digests[name] = ''
    return digests


def _jsonable(value: Any, depth: int = 0) -> Any:
    """Return `value` as plain JSON (floats rounded, long lists cut)."""
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, (int, float)) or hasattr(value, 'item'):
        try:
            v = float(value) if not isinstance(value, int) else value
        except (TypeError, ValueError):
            return str(value)
        if isinstance(v, float):
            return round(v, 6) if math.isfinite(v) else str(v)
        return v
    if depth > 3:
        return str(value)[:200]
    if isinstance(value, dict):
        return {str(k): _jsonable(v, depth + 1) for k, v in value.items()}
    if isinstance(value, (list, tuple, set, frozenset)):
        items = list(value)
        cut = [_jsonable(v, depth + 1) for v in items[:50]]
        return cut + ([f'... {len(items) - 50} more'] if len(items) > 50 else [])
    return str(value)[:200]


def run_one(evaluate: Evaluate, env: str, seed: int, values: dict, domain: int,
            log_path: str) -> dict:
    """Run one simulation in this process (a Ray task's body): its own ROS domain, its output
    (also C-level) into `log_path`; return the robustness per property and what happened."""
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    os.environ['ROS_DOMAIN_ID'] = str(domain)
    values = dict(values)
    scenario = values.pop('scenario')
    sys.stdout.flush()
    sys.stderr.flush()
    saved = os.dup(1), os.dup(2)
    log = os.open(log_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    os.dup2(log, 1)
    os.dup2(log, 2)
    cpu, wall = time.process_time(), time.monotonic()
    failure = None
    try:
        props, info = evaluate(env, scenario, seed, values)
    except Exception as e:  # noqa: BLE001 - any failure of a simulation is recorded, not fatal
        failure = e
    finally:
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, log):
            os.close(fd)
    if failure is not None:
        # the log travels with the error: on a cluster, log_path is on the worker's machine
        raise SimulationError(f'{type(failure).__name__}: {failure}',
                              _log_tail(log_path)) from failure
    props = {str(k): float(v) for k, v in dict(props).items()}
    if not props:
        raise ValueError(f'{scenario}: the STL evaluation returned no property')
    if any(math.isnan(v) for v in props.values()):
        raise ValueError(f'{scenario}: an STL robustness is NaN: {props}')
    return {'robustness': props, 'info': _jsonable(info),
            'cpu_s': round(time.process_time() - cpu, 3),
            'wall_s': round(time.monotonic() - wall, 3), 'host': socket.gethostname()}


def check_address(address: str) -> None:
    """Fail with one line unless a TCP connection to the Ray head `address` opens in time."""
    if address == 'auto':
        return
    host, _, port = address.removeprefix('ray://').rpartition(':')
    try:
        port_number = int(port)
    except ValueError as e:
        raise ValueError(f'--ray must be HOST:PORT (or auto), got {address!r}') from e
    try:
        socket.create_connection((host or 'localhost', port_number),
                                 timeout=CONNECT_TIMEOUT).close()
    except OSError as e:
        raise OSError(f'--ray {address}: no Ray head answers there within '
                      f'{CONNECT_TIMEOUT:g} s ({e.strerror or e}); start one with '
                      '`ray start --head` or leave --ray out for a local run') from None


def start_ray(address: str | None, workers: int) -> None:
    """Connect to the Ray cluster at `address`, or start a local one of `workers` CPUs."""
    os.environ['RAY_USAGE_STATS_ENABLED'] = '0'
    import ray

    if ray.is_initialized():
        return
    if address:
        check_address(address)
        ray.init(address=address, log_to_driver=False, logging_level='ERROR')
        return
    # the workers import what this driver imports (the source tree in tests, the overlay else)
    path = os.pathsep.join(p for p in sys.path if p and os.path.isdir(p))
    ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False,
             logging_level='ERROR', runtime_env={'env_vars': {
                 'PYTHONPATH': path, 'RAY_USAGE_STATS_ENABLED': '0'}})


def _log_tail(path: str) -> str:
    try:
        return Path(path).read_text(errors='replace')[-LOG_TAIL:]
    except OSError:
        return f'(no log: {path} is not readable here)'


def _error_text(exc: BaseException) -> str:
    import ray.exceptions

    if isinstance(exc, ray.exceptions.RayTaskError):
        cause = getattr(exc, 'cause', None)
        if isinstance(cause, SimulationError):
            return str(cause)
        if cause is not None and not isinstance(cause, ray.exceptions.RayTaskError):
            return f'{type(cause).__name__}: {cause}'.strip()
        lines = [ln for ln in str(exc).strip().splitlines() if ln.strip()]
        return lines[-1] if lines else type(exc).__name__
    first = (str(exc).strip().splitlines() or [type(exc).__name__])[0]
    return f'{type(exc).__name__}: {first}'


def settings_of(env: str, search: str, budget: int, seed: int, sampler: str,
                space: Sequence[Dimension], workers: int, address: str | None,
                duration: float | None = None, code: dict | None = None) -> dict:
    return {'environment': env, 'search': search, 'budget': budget, 'seed': seed,
            'seed_use': 'sampler seed and the fast-loop seed of every simulation',
            'sampler': 'random' if search == 'random' else sampler,
            'space': {d.name: d.to_json() for d in space}, 'workers': workers,
            'ray': address or 'local',
            'duration_s': duration if duration is not None else "the fast loop's own end",
            'code': code or {}}


def _same_search(a: dict, b: dict) -> bool:
    keys = ('environment', 'search', 'budget', 'seed', 'sampler', 'space', 'duration_s')
    return all(a.get(k) == b.get(k) for k in keys)


def open_study(out: Path, settings: dict, resume: bool, sampler):
    """Create (or, with `resume`, reopen) the study of this search in OUT/study.db."""
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    storage = f'sqlite:///{(out / "study.db").resolve()}'
    name = settings['search']
    existing = [s.study_name for s in optuna.get_all_study_summaries(storage)] \
        if (out / 'study.db').exists() else []
    if name in existing and not resume:
        raise ValueError(f'{out} already holds a {name} search: add --resume to go on with it, '
                         'or choose another --out')
    study = optuna.create_study(storage=storage, study_name=name, direction='minimize',
                                sampler=sampler, load_if_exists=True)
    before = study.user_attrs.get('settings')
    if before is None:
        study.set_user_attr('settings', settings)
    elif not _same_search(before, settings):
        diff = [k for k in ('environment', 'budget', 'seed', 'sampler', 'space', 'duration_s')
                if before.get(k) != settings.get(k)]
        raise ValueError(f'cannot resume the {name} search in {out}: its '
                         f'{", ".join(diff)} differ from this command\'s')
    return study


def finished(study) -> list:
    """Return the trials that spent a simulation: completed, or failed with a recorded error."""
    from optuna.trial import TrialState

    return [t for t in study.get_trials(deepcopy=False)
            if t.state == TrialState.COMPLETE
            or (t.state == TrialState.FAIL and 'error' in t.user_attrs)]


def _close_interrupted(study) -> int:
    """Mark the trials an interrupted run left RUNNING as failed (not counted); return how many."""
    from optuna.trial import TrialState

    stale = [t for t in study.get_trials(deepcopy=False) if t.state == TrialState.RUNNING]
    for t in stale:
        study._storage.set_trial_user_attr(t._trial_id, 'interrupted', True)
        study._storage.set_trial_state_values(t._trial_id, TrialState.FAIL)
    return len(stale)


def _describe(values: dict) -> str:
    return ' '.join(f'{k}={v:.3g}' if isinstance(v, float) else f'{k}={v}'
                    for k, v in values.items())


def search(study, space: Sequence[Dimension], env: str, budget: int, seed: int, workers: int,
           domain_base: int, out: Path, evaluate: Evaluate,
           on_result: Callable[[], None] | None = None) -> None:
    """Run the study's simulations as Ray tasks, `workers` at a time, until `budget` are spent."""
    import optuna
    import ray

    dists, fixed = _distributions(space)
    order = [d.name for d in space]
    task = ray.remote(num_cpus=1, max_retries=0)(run_one)
    logs = out / 'logs'
    logs.mkdir(parents=True, exist_ok=True)
    interrupted = _close_interrupted(study)
    if interrupted:
        print(f'falsify: {interrupted} simulation(s) an earlier run left unfinished are run again',
              file=sys.stderr, flush=True)
    spent = len(finished(study))
    started, spent_before = time.monotonic(), spent
    in_flight: dict = {}  # ray ref -> (trial, values, slot, log path)
    free_slots = list(range(workers))
    best = min((t.value for t in finished(study) if t.value is not None), default=math.inf)
    try:
        while spent + len(in_flight) < budget or in_flight:
            while free_slots and spent + len(in_flight) < budget:
                slot = free_slots.pop(0)
                trial = study.ask(dists)
                values = {name: trial.params.get(name, fixed.get(name)) for name in order}
                log_path = str((logs / f'{study.study_name}-{trial.number}.log').resolve())
                ref = task.remote(evaluate, env, seed, values, domain_base + slot, log_path)
                in_flight[ref] = (trial, values, slot, log_path)
            ready, _ = ray.wait(list(in_flight), num_returns=1)
            trial, values, slot, log_path = in_flight.pop(ready[0])
            free_slots.append(slot)
            trial.set_user_attr('values', dict(values))  # exact: a violation replays as found
            trial.set_user_attr('domain', domain_base + slot)
            try:
                result = ray.get(ready[0])
            except (ray.exceptions.RayError, OSError) as exc:
                error = _error_text(exc)
                trial.set_user_attr('error', error[:500])
                cause = getattr(exc, 'cause', None)
                trial.set_user_attr('log', cause.log if isinstance(cause, SimulationError)
                                    else _log_tail(log_path))
                study.tell(trial, state=optuna.trial.TrialState.FAIL)
                outcome = f'ERROR {error[:160]}'
            else:
                props = result['robustness']
                value = min(props.values())
                for key in ('robustness', 'info', 'cpu_s', 'wall_s', 'host'):
                    trial.set_user_attr(key, result[key])
                # Optuna's samplers need finite values; the true value stays in the attributes
                study.tell(trial, max(min(value, 1e9), -1e9))
                best = min(best, value)
                worst = min(props, key=props.get)
                outcome = (f'robustness {value:.3g}' + (f' (violated: {worst})' if value < 0
                                                         else '') + f', best {best:.3g}')
            finally:
                Path(log_path).unlink(missing_ok=True)
            spent += 1
            elapsed = time.monotonic() - started
            left = elapsed / (spent - spent_before) * (budget - spent)
            print(f'falsify {study.study_name} {spent}/{budget} ({elapsed:.0f} s, ~{left:.0f} s '
                  f'left): {_describe(values)} -> {outcome}', file=sys.stderr, flush=True)
            if on_result:
                on_result()
    except BaseException:
        for ref in in_flight:
            ray.cancel(ref, force=True)
        raise
    finally:
        try:
            logs.rmdir()
        except OSError:
            pass


def run_falsify(env: str, budget: int, search_kind: str, out: Path, *,
                address: str | None = None, workers: int = 1, resume: bool = False,
                seed: int = 0, sampler: str = 'tpe', params: Sequence[str] = (),
                confirm: int = 0, propose: bool = False, domain_base: int = DOMAIN_BASE,
                duration: float | None = None, evaluate: Evaluate | None = None,
                space: Sequence[Dimension] | None = None) -> dict:
    """Run one search of `budget` simulations into `out` and write its report; return it.

    `evaluate` and `space` default to the fast loop with STL and the environment's
    SEARCH_SPACE; tests give a closed-form objective instead.
    """
    from safety_tools import falsify_report

    if search_kind not in SEARCHES:
        raise ValueError(f'--search must be one of {", ".join(SEARCHES)}, got {search_kind!r}')
    if sampler not in SAMPLERS:
        raise ValueError(f'--sampler must be one of {", ".join(SAMPLERS)}, got {sampler!r}')
    if budget < 1:
        raise ValueError(f'--budget must be at least 1 simulation, got {budget}')
    if workers < 1:
        raise ValueError(f'--workers must be at least 1, got {workers}')
    if confirm < 0:
        raise ValueError(f'--confirm must be 0 or more, got {confirm}')
    if not 0 <= domain_base or domain_base + workers > 232:
        raise ValueError(f'--domain {domain_base} with {workers} workers leaves the ROS '
                         'domains 0-232')
    if duration is not None and not (math.isfinite(duration) and duration > 0):
        raise ValueError(f'--duration must be a positive number of sim seconds, got {duration}')
    space = narrow(space if space is not None else search_space(env), params)
    code = {}
    if evaluate is None:
        evaluate = functools.partial(simulate, duration=duration)
        code = code_files()
    settings = settings_of(env, search_kind, budget, seed, sampler, space, workers, address,
                           duration, code)
    chosen = make_sampler(search_kind, sampler, seed, workers, budget)
    if out.exists() and not out.is_dir():
        raise ValueError(f'--out {out} is a file, not a folder')
    start_ray(address, workers)
    out.mkdir(parents=True, exist_ok=True)
    study = open_study(out, settings, resume, chosen)
    falsify_report.write_json(out, env)  # a run that stops early still shows what it did
    search(study, space, env, budget, seed, workers, domain_base, out, evaluate,
           on_result=lambda: falsify_report.write_json(out, env))
    confirmations = None
    if confirm:
        from safety_tools.falsify_confirm import confirm_violations

        confirmations = confirm_violations(study, env, seed, confirm, domain_base)
        study.set_user_attr('confirmations', confirmations)
    return falsify_report.write_report(out, env, propose=propose)
