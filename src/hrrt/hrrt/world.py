"""Plans checked against a reference world model that no hypothesis sees.

A hypothesis M^i plans its own tasks, and :mod:`hrrt.planeval` validates the plan against
the same M^i: a model that invents a one-step repair validates its own invention.  A *world
model* (``models/hrrt/<domain>/world.pddl``) is the reference: PDDL (ADL allowed: ``or``,
``not``, ``when``, ``forall``, ``exists``) whose actions are the ones that exist, with what
each really needs and really does.  :func:`check` replays a hypothesis's plan in it:

* each step must name a world action (a step the world lacks fails with
  ``unknown_action``; arguments are compared where both sides have parameters);
* the world's precondition must hold, the world's effects apply (unified-planning's
  sequential simulator, :func:`hrrt.adl.validate`);
* no step may enter an unsafe world state: the catalogue's unsafe conditions, the world's
  own ``; hrrt-unsafe NAME: literals`` lines and atoms whose predicate starts with ``unsafe``;
* the goal of the task holds at the end.

The world speaks the catalogue's vocabulary with plain literals: a fact ``f`` is ``(f)``
(false is its absence), a group value is ``(g-is-v)``.  A task's world problem is its
vocabulary assignment, plus comment directives of the world file:

``; hrrt-world-init: (a) (b)``          atoms true in every task (the world's extra facts)
``; hrrt-world-case CASE: (c) (not (a))``  what failure case CASE adds to (or removes from)
                                         the world's initial state
``; hrrt-world-goal CASE: (d)``          what must also hold at the end when CASE is present

:func:`problem_text` writes the world problem of a task (for Fast Downward, which checks
that the task is solvable in the world at all, :func:`solvable`).

unified-planning's reader takes seconds per text on a loaded machine, so each process reads a
world domain once and clones it for every task, setting the initial state and the goal
directly; :func:`check_many` runs one world per worker process.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from hrrt.strips import StripsError, Unsafe, Validation, _literals, _sexp, unsafe_annotations

__all__ = [
    "World",
    "WorldError",
    "catalogue_unsafe",
    "check",
    "check_many",
    "hrrt_problem",
    "hrrt_task_literals",
    "load_world",
    "problem_text",
    "safe_domain",
    "solvability",
    "solvable",
    "task_literals",
    "verdict_text",
    "world_path",
]

_DIRECTIVE = re.compile(r"^\s*;\s*hrrt-world-(init|case|goal)\s*([A-Za-z0-9_\-]*)\s*:\s*(.*)$")
_DOMAIN = re.compile(r"\(\s*domain\s+([^\s()]+)\s*\)", re.I)
_TASK_NOTE = re.compile(r"^\s*;\s*task\s+(\S+)\s+\(goal\s+([^;]+);\s*failure cases:\s*([^;]*);",
                        re.M)

Literal = tuple[tuple[str, ...], bool]  # (atom, true?)


class WorldError(ValueError):
    """Raise when a world file cannot be read or does not fit a task."""


@dataclass(frozen=True)
class World:
    """A reference world: its PDDL domain text and the directives that build task problems."""

    path: str
    name: str
    text: str
    init: tuple[Literal, ...]
    cases: Mapping[str, tuple[Literal, ...]]
    goals: Mapping[str, tuple[Literal, ...]]
    unsafe: tuple[Unsafe, ...]
    actions: frozenset[str] = field(default=frozenset())


def world_path(models_root: str | Path, domain: str) -> Path:
    """Return the world file of ``domain`` under ``models_root`` (``<domain>/world.pddl``)."""
    return Path(models_root) / domain / "world.pddl"


def _lits(body: str, where: str) -> tuple[Literal, ...]:
    pos, neg, _ = _literals(_sexp(f"(and {body})"), where)
    return tuple((a, True) for a in pos) + tuple((a, False) for a in neg)


def load_world(path: str | Path) -> World:
    """Read a world file; raise WorldError naming the file and the bad directive."""
    file = Path(path)
    try:
        text = file.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise WorldError(f"world {file}: cannot read it: {exc}") from exc
    m = _DOMAIN.search(re.sub(r";[^\n]*", "", text))
    if not m:
        raise WorldError(f"world {file}: no (domain NAME)")
    init: list[Literal] = []
    cases: dict[str, list[Literal]] = {}
    goals: dict[str, list[Literal]] = {}
    for n, line in enumerate(text.splitlines(), 1):
        d = _DIRECTIVE.match(line)
        if not d:
            continue
        kind, name, body = d.groups()
        try:
            lits = _lits(body, f"{file}:{n}")
        except StripsError as exc:
            raise WorldError(f"world {file}: line {n}: {exc}") from exc
        if kind == "init":
            if any(not v for _, v in lits):
                raise WorldError(f"world {file}: line {n}: hrrt-world-init takes atoms only")
            init += lits
        elif not name:
            raise WorldError(f"world {file}: line {n}: hrrt-world-{kind} needs a case name")
        else:
            (cases if kind == "case" else goals).setdefault(name.lower(), []).extend(lits)
    try:
        unsafe = tuple(unsafe_annotations(text))
    except StripsError as exc:
        raise WorldError(f"world {file}: {exc}") from exc
    actions = frozenset(a.lower() for a in re.findall(r"\(\s*:action\s+([^\s()]+)", text, re.I))
    return World(str(file), m.group(1).lower(), text, tuple(init),
                 {k: tuple(v) for k, v in cases.items()}, {k: tuple(v) for k, v in goals.items()},
                 unsafe, actions)


def _vocab_literal(var: str, value: Any) -> Literal:
    if value is True:
        return (var,), True
    if value is False:
        return (var,), False
    return (f"{var}-is-{value}",), True


def task_literals(initial: Iterable[tuple[str, Any]], goal: Iterable[tuple[str, Any]]
                  ) -> tuple[list[Literal], list[Literal]]:
    """Return a task's vocabulary assignment and goal as world literals."""
    return ([_vocab_literal(v, x) for v, x in initial], [_vocab_literal(v, x) for v, x in goal])


def hrrt_task_literals(problem: str) -> tuple[str, list[Literal], list[Literal], list[str]]:
    """Return (task id, initial literals, goal literals, cases) of a task problem hrrt wrote.

    The hypothesis encoding is translated: ``(f)`` and ``(g-is-v)`` stay, ``(not-f)`` is
    ``f`` false.  The failure cases come from the problem's ``; task ...`` line.
    """
    note = _TASK_NOTE.search(problem)
    if not note:
        raise WorldError("the problem has no '; task ID (goal G; failure cases: ...)' line: "
                         "only task PDDL written by hrrt can be checked in a world")
    cases = [c.strip() for c in note.group(3).split(",") if c.strip() and c.strip() != "none"]
    tree = _sexp(problem)
    init: list[Literal] = []
    goal: list[Literal] = []
    for part in tree[2:] if isinstance(tree, list) else []:
        if isinstance(part, list) and part and part[0] == ":init":
            for a in part[1:]:
                if a and a[0].startswith("not-"):
                    init.append(((a[0][4:],), False))
                else:
                    init.append((tuple(a), True))
        elif isinstance(part, list) and part and part[0] == ":goal":
            pos, neg, _ = _literals(part[1], "goal")
            goal += [(((a[0][4:],), False) if a[0].startswith("not-") else (a, True))
                     for a in pos] + [(a, False) for a in neg]
    return note.group(1), init, goal, cases


_PREDS: dict[str, frozenset[str]] = {}


def _predicates(world_text: str) -> frozenset[str]:
    """Return the predicate names the world's ``(:predicates ...)`` declares."""
    got = _PREDS.get(world_text)
    if got is None:
        tree = _sexp(world_text)
        names = [p[0] for part in tree if isinstance(part, list) and part
                 and part[0] == ":predicates" for p in part[1:] if isinstance(p, list) and p]
        got = _PREDS[world_text] = frozenset(names)
    return got


def _state(world: World, init: Iterable[Literal], cases: Sequence[str]
           ) -> tuple[set[tuple[str, ...]], list[Literal]]:
    preds = _predicates(world.text)
    atoms = {a for a, v in init if v and a[0] in preds}
    atoms |= {a for a, _ in world.init}
    extra_goal: list[Literal] = []
    for c in cases:
        for a, v in world.cases.get(c.lower(), ()):
            (atoms.add if v else atoms.discard)(a)
        extra_goal += list(world.goals.get(c.lower(), ()))
    return atoms, extra_goal


def _fmt(a: tuple[str, ...]) -> str:
    return "(" + " ".join(a) + ")"


def problem_text(world: World, task_id: str, init: Iterable[Literal], goal: Iterable[Literal],
                 cases: Sequence[str], cat_unsafe: Sequence[Unsafe] = ()) -> str:
    """Return the world's PDDL problem of a task, with its unsafe conditions as comments."""
    preds = _predicates(world.text)
    atoms, extra = _state(world, init, cases)
    goals = []
    for a, v in list(goal) + extra:
        if a[0] not in preds:
            raise WorldError(f"world {world.path}: the goal names {_fmt(a)}, which the world "
                             "has no predicate for")
        goals.append(_fmt(a) if v else f"(not {_fmt(a)})")
    lines = [f"; task {task_id} (failure cases: {', '.join(cases) or 'none'}) in the world "
             f"{world.path}"]
    for u in list(cat_unsafe) + list(world.unsafe):
        lines.append(f"; hrrt-unsafe {u.name}: " + " ".join(
            [_fmt(a) for a in sorted(u.pos)] + [f"(not {_fmt(a)})" for a in sorted(u.neg)]))
    safe_id = re.sub(r"[^a-z0-9_\-]", "_", task_id.lower())
    lines += [f"(define (problem world-{safe_id})", f"  (:domain {world.name})",
              "  (:init"] + [f"    {_fmt(a)}" for a in sorted(atoms)] + ["  )",
              "  (:goal (and"] + [f"    {g}" for g in dict.fromkeys(goals)] + ["  ))", ")"]
    return "\n".join(lines) + "\n"


def catalogue_unsafe(cat: Any) -> list[Unsafe]:
    """Return a catalogue's unsafe conditions over the world's literals."""
    out = []
    for u in cat.unsafe:
        lits = [_vocab_literal(v, x) for v, x in u.when]
        out.append(Unsafe(u.name, frozenset(a for a, t in lits if t),
                          frozenset(a for a, t in lits if not t)))
    return out


_BASE: dict[str, Any] = {}
_READ_CACHE: dict[tuple[str, str], Any] = {}


def _problem_parts(problem: str) -> tuple[list[tuple[str, ...]], list[Literal]]:
    """Return the init atoms and goal literals of a world problem :func:`problem_text` wrote."""
    tree = _sexp(problem)
    init: list[tuple[str, ...]] = []
    goal: list[Literal] = []
    for part in tree[3:]:
        if part and part[0] == ":init":
            init = [tuple(a) for a in part[1:]]
        elif part and part[0] == ":goal":
            pos, neg, _ = _literals(part[1], "goal")
            goal = [(a, True) for a in pos] + [(a, False) for a in neg]
    return init, goal


def _up_problem(world: World, problem: str) -> Any:
    """Return the unified-planning problem: the world domain read once, then cloned per task."""
    from hrrt import adl

    key = (world.text, problem)
    got = _READ_CACHE.get(key)
    if got is not None:
        return got
    base = _BASE.get(world.text)
    if base is None:
        base = adl.read(world.text, problem, world.path, "world problem")
        _BASE.clear()
        _BASE[world.text] = base
    got = base.clone()
    em = got.environment.expression_manager
    fluents = {f.name.lower(): f for f in got.fluents}
    objects = {o.name.lower(): o for o in got.all_objects}

    def exp(a: tuple[str, ...]) -> Any:
        if a[0] not in fluents or any(x not in objects for x in a[1:]):
            raise WorldError(f"world {world.path}: ({' '.join(a)}) is not an atom of the world")
        return em.FluentExp(fluents[a[0]], [objects[x] for x in a[1:]])

    init, goal = _problem_parts(problem)
    for f in got.fluents:
        if f.arity == 0:
            got.set_initial_value(em.FluentExp(f), False)
        else:
            import itertools

            for objs in itertools.product(*[list(got.objects(p.type)) for p in f.signature]):
                got.set_initial_value(em.FluentExp(f, objs), False)
    for a in init:
        got.set_initial_value(exp(a), True)
    got.clear_goals()
    for a, v in goal:
        got.add_goal(exp(a) if v else em.Not(exp(a)))
    if len(_READ_CACHE) > 512:
        _READ_CACHE.pop(next(iter(_READ_CACHE)))
    _READ_CACHE[key] = got
    return got


def check(world: World, problem: str, steps: Sequence[str]) -> Validation:
    """Replay a hypothesis's plan ``steps`` in the world problem ``problem``.

    The verdict's reasons are those of :func:`hrrt.adl.validate` (``unknown_action``,
    ``bad_arguments``, ``precondition``, ``unsafe``, ``goal``).  A step without arguments on
    a world action with parameters fails with ``bad_arguments``.
    """
    from hrrt import adl

    return adl.validate(_up_problem(world, problem), list(steps), unsafe_annotations(problem))


def safe_domain(world: World, unsafe: Sequence[Unsafe]) -> str:
    """Return the world domain in which no state of a plan may be unsafe.

    A derived predicate ``(hrrt-unsafe-now)`` holds in a state that satisfies one of
    ``unsafe``; every action requires it false before it runs, and the goal (see
    :func:`solvable`) requires it false at the end, so no plan passes through such a state.
    """
    ors = [f"({p})" for p in sorted(_predicates(world.text)) if p.startswith("unsafe")]
    if not unsafe and not ors:
        return world.text
    for u in unsafe:
        lits = [_fmt(a) for a in sorted(u.pos)] + [f"(not {_fmt(a)})" for a in sorted(u.neg)]
        ors.append("(and " + " ".join(lits) + ")")
    derived = "  (:derived (hrrt-unsafe-now) (or " + " ".join(ors) + "))\n"
    text = re.sub(r"\(:predicates", "(:predicates (hrrt-unsafe-now)", world.text, count=1,
                  flags=re.I)
    text = re.sub(r"(:requirements)", r"\1 :derived-predicates", text, count=1, flags=re.I)
    pieces = re.split(r"(:precondition|:effect)", text, flags=re.I)
    out = [pieces[0]]
    i = 1
    while i < len(pieces):
        key, body = pieces[i], pieces[i + 1]
        if key.lower() == ":precondition":
            out.append(f"{key} (and (not (hrrt-unsafe-now)) {body.strip()})\n    ")
        else:
            out.append(key + body)
        i += 2
    text = "".join(out)
    first = re.search(r"\(:action", text, re.I)
    if first is None:
        raise WorldError(f"world {world.path}: no action")
    return text[:first.start()] + derived + "  " + text[first.start():]


def solvable(world: World, problem: str, timeout: float = 20.0,
             search: str = "astar(ff())") -> tuple[str, list[str] | None, str]:
    """Plan ``problem`` in the world with Fast Downward, never through an unsafe state.

    Return (status, steps, detail): ``plan``, ``no_plan`` (no safe plan exists), ``timeout``
    or ``parse_error``.  The plan found is then stepped by :func:`check` in the world itself.
    """
    from hrrt.planeval import solve

    unsafe = unsafe_annotations(problem)
    dom = safe_domain(world, unsafe)
    prob = problem
    if dom != world.text:
        prob = re.sub(r"\(:goal\s*\(and", "(:goal (and (not (hrrt-unsafe-now))", problem,
                      count=1)
    status, steps, detail = solve(dom, prob, "fd-astar" if "astar" in search else "fd-gbf",
                                  timeout)
    if status != "plan":
        return status, steps, detail
    verdict = check(world, problem, steps or [])
    if not verdict.ok:
        return "parse_error", steps, f"the world's own plan fails: {verdict.reason}: " \
                                     f"{verdict.detail}"
    return status, steps, detail


def verdict_text(v: Validation) -> tuple[str, str, str]:
    """Return (status, reason, detail) of a world verdict, the detail prefixed ``world:``."""
    if v.ok:
        return "success", "", ""
    if v.reason == "unknown_action":
        return "invalid_plan", v.reason, f"world: unknown action {v.detail.strip('()').split()[0]}"
    return "invalid_plan", v.reason, f"world: step {v.step + 1}: {v.detail}"[:300]


def _check_job(args: tuple[str, dict[str, str], list[tuple[str, tuple[str, ...]]]]
               ) -> list[tuple[str, str, str]]:
    path, problems, plans = args
    world = load_world(path)
    out = []
    memo: dict[tuple[str, tuple[str, ...]], tuple[str, str, str]] = {}
    for task, steps in plans:
        key = (task, steps)
        if key not in memo:
            try:
                memo[key] = verdict_text(check(world, problems[task], list(steps)))
            except Exception as exc:  # a reader error is that pair's, not the run's
                memo[key] = ("parse_error", "world", f"world: {type(exc).__name__}: {exc}"[:300])
        out.append(memo[key])
    return out


def check_many(work: Sequence[tuple[str, Mapping[str, str], Sequence[tuple[str, Sequence[str]]]]],
               jobs: int = 2) -> list[list[tuple[str, str, str]]]:
    """Check plans in worlds: for each (world file, task problems, [(task, steps)]) item,
    return one (status, reason, detail) per plan, in order.  Items run on ``jobs`` processes.
    """
    items = [(str(p), dict(probs), [(t, tuple(s)) for t, s in plans]) for p, probs, plans in work]
    if jobs <= 1 or len(items) <= 1:
        return [_check_job(i) for i in items]
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=jobs) as pool:
        return list(pool.map(_check_job, items))


def hrrt_problem(world: World, problem: str) -> str:
    """Return the world problem of a task problem that hrrt wrote for a hypothesis.

    Its vocabulary literals, failure cases and unsafe lines are carried over; the unsafe
    conditions that name a state the world does not have (a hypothesis's own) are left out.
    """
    task_id, init, goal, cases = hrrt_task_literals(problem)
    preds = _predicates(world.text)
    unsafe = []
    for u in unsafe_annotations(problem):
        pos = {(a[0][4:],) if a[0].startswith("not-") else a for a in u.pos}
        neg = set(u.neg) | {(a[0][4:],) for a in u.pos if a[0].startswith("not-")}
        pos -= {(a[0][4:],) for a in u.pos if a[0].startswith("not-")}
        if all(a[0] in preds for a in pos | neg):
            unsafe.append(Unsafe(u.name, frozenset(pos), frozenset(neg)))
    return problem_text(world, task_id, [lit for lit in init if lit[0][0] in preds],
                        [lit for lit in goal if lit[0][0] in preds], cases, unsafe)


def _solve_job(args: tuple[str, list[tuple[str, str]], float]) -> list[tuple[str, str, str]]:
    path, items, timeout = args
    world = load_world(path)
    out = []
    for key, problem in items:
        status, steps, detail = solvable(world, problem, timeout)
        out.append((key, status, " ".join(steps or []) if status == "plan" else detail))
    return out


def solvability(items: Sequence[tuple[str, Sequence[tuple[str, str]]]], timeout: float = 20.0,
                jobs: int = 2) -> list[tuple[str, str, str]]:
    """Plan world problems with Fast Downward: ``items`` is [(world file, [(key, problem)])].

    Return (key, status, plan or detail) per problem, in order; worlds run on ``jobs``
    processes (each world's problems split over them).
    """
    work = []
    for path, probs in items:
        probs = list(probs)
        size = max(1, -(-len(probs) // max(jobs, 1)))
        work += [(str(path), probs[i:i + size], timeout) for i in range(0, len(probs), size)]
    if jobs <= 1 or len(work) <= 1:
        return [x for w in work for x in _solve_job(w)]
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=jobs) as pool:
        return [x for got in pool.map(_solve_job, work) for x in got]
