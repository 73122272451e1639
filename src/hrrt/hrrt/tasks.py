"""Failure-case catalogues of the planning domains and the seeded task generator.

A *catalogue* (YAML, ``format: hrrt-catalogue/1``, one per domain in
``models/hrrt/<domain>/catalogue.yaml``) fixes a domain's state *vocabulary* (facts and
groups, named like model states), its nominal initial state, its task goals, the safety
conditions every goal includes (``safety_goal``), the domain's *unsafe* conditions (partial
states that no plan may enter) and the *failure cases*: named conditions over the vocabulary,
each with a cited public source.  A failure case puts its ``initial`` literals into the
initial state of a task and, where the case needs it, adds ``goal`` literals (what must be
true at the end when the case is present).  The catalogue is written before any red-teaming
iteration; the hypotheses M^0..M^N are judged against it, never the other way round.

The vocabulary is independent of the hypotheses: a failure case may name a fact that M^0 does
not model yet.  :mod:`hrrt.planeval` then still asserts it in the task's PDDL problem (as a
state no action of that hypothesis changes), so a hypothesis that cannot handle it fails
honestly (no plan, or a plan that enters an unsafe state).

:func:`generate` draws ``n`` tasks from a catalogue with a seeded random stream: a task goal,
then a random subset of 0..3 of the failure cases that apply to that goal (compatible with
each other, and with an initial state that no unsafe condition already holds in).  The same catalogue,
seed and :data:`GENERATOR_VERSION` give the same tasks on every machine (the stream is
``random.Random`` seeded from a SHA-256 of the version, seed and domain).
"""

from __future__ import annotations

import hashlib
import os
import random
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping, Sequence

from hrrt.model import Value, dump_yaml, format_condition, load_yaml_text

__all__ = [
    "CATALOGUE_FORMAT",
    "Catalogue",
    "CatalogueError",
    "FailureCase",
    "GENERATOR_VERSION",
    "MAX_CASES",
    "Task",
    "TaskGoal",
    "UnsafeSpec",
    "generate",
    "load_catalogue",
    "tasks_to_yaml",
]

CATALOGUE_FORMAT = "hrrt-catalogue/1"
#: Bump whenever the generator's draw changes (every result records it).
GENERATOR_VERSION = 1
#: The most failure cases in one task.
MAX_CASES = 3
_TRIES = 200


class CatalogueError(ValueError):
    """Raise when a catalogue file is missing or invalid."""


@dataclass(frozen=True)
class TaskGoal:
    """A task goal of a domain: initial-state overrides and the goal literals."""

    name: str
    goal: tuple[tuple[str, Value], ...]
    initial: tuple[tuple[str, Value], ...] = ()
    doc: str = ""


@dataclass(frozen=True)
class UnsafeSpec:
    """A named unsafe condition over the vocabulary (no state of a plan may satisfy it)."""

    name: str
    when: tuple[tuple[str, Value], ...]
    doc: str = ""


@dataclass(frozen=True)
class FailureCase:
    """A failure case: a named condition over the vocabulary with its public source."""

    name: str
    title: str
    description: str
    source: Mapping[str, str]
    initial: tuple[tuple[str, Value], ...]
    goal: tuple[tuple[str, Value], ...] = ()
    goals: tuple[str, ...] = ()
    excludes: tuple[str, ...] = ()


@dataclass(frozen=True)
class Catalogue:
    """A domain's vocabulary, goals, unsafe conditions and failure-case catalogue."""

    domain: str
    title: str
    facts: tuple[str, ...]
    groups: tuple[tuple[str, tuple[str, ...]], ...]
    nominal: tuple[tuple[str, Value], ...]
    goals: tuple[TaskGoal, ...]
    safety_goal: tuple[tuple[str, Value], ...]
    unsafe: tuple[UnsafeSpec, ...]
    cases: tuple[FailureCase, ...]
    description: str = ""
    origin: str = field(default="<catalogue>", compare=False)

    @property
    def variables(self) -> tuple[str, ...]:
        """Return the vocabulary: facts first, then groups."""
        return self.facts + tuple(g for g, _ in self.groups)

    def values(self, var: str) -> tuple[str, ...] | None:
        """Return a group's values (None for a fact)."""
        return dict(self.groups).get(var)

    def case(self, name: str) -> FailureCase:
        """Return the failure case called ``name``."""
        for c in self.cases:
            if c.name == name:
                return c
        raise KeyError(name)

    def goal(self, name: str) -> TaskGoal:
        """Return the task goal called ``name``."""
        for g in self.goals:
            if g.name == name:
                return g
        raise KeyError(name)

    def nominal_assignment(self) -> dict[str, Value]:
        """Return the full nominal initial assignment (facts false, groups first value)."""
        full: dict[str, Value] = {f: False for f in self.facts}
        full.update({g: values[0] for g, values in self.groups})
        full.update(dict(self.nominal))
        return full

    def unsafe_in(self, state: Mapping[str, Value]) -> list[str]:
        """Return the unsafe conditions a full assignment satisfies."""
        return [u.name for u in self.unsafe
                if all(state.get(var) == value for var, value in u.when)]


@dataclass(frozen=True)
class Task:
    """One generated task: full initial assignment over the vocabulary and goal literals."""

    id: str
    domain: str
    index: int
    goal_name: str
    cases: tuple[str, ...]
    initial: tuple[tuple[str, Value], ...]
    goal: tuple[tuple[str, Value], ...]
    seed: int
    version: int = GENERATOR_VERSION

    def to_dict(self) -> dict[str, Any]:
        """Return the task as a plain mapping (for the task files of a result)."""
        return {"id": self.id, "goal_name": self.goal_name, "cases": list(self.cases),
                "initial": dict(self.initial), "goal": dict(self.goal)}


# -- loading ---------------------------------------------------------------------------------
def _fail(origin: str, where: str, message: str) -> CatalogueError:
    return CatalogueError(f"{origin}: {where}: {message}")


def _condition(raw: Any, facts: set[str], groups: dict[str, tuple[str, ...]], origin: str,
               where: str) -> tuple[tuple[str, Value], ...]:
    if raw is None:
        return ()
    if not isinstance(raw, Mapping):
        raise _fail(origin, where, f"expected a mapping, got {type(raw).__name__}")
    out = []
    for var, value in raw.items():
        if var in facts:
            if not isinstance(value, bool):
                raise _fail(origin, f"{where}.{var}", f"fact takes true or false, got {value!r}")
        elif var in groups:
            if value not in groups[var] or isinstance(value, bool):
                raise _fail(origin, f"{where}.{var}",
                            f"group takes one of {', '.join(groups[var])}, got {value!r}")
        else:
            raise _fail(origin, f"{where}.{var}", "not in the vocabulary")
        out.append((str(var), value))
    return tuple(out)


def load_catalogue(path: str | os.PathLike[str]) -> Catalogue:
    """Load and validate a catalogue file; raise CatalogueError naming the field."""
    file = Path(path)
    origin = str(file)
    if not file.is_file():
        raise CatalogueError(f"{origin}: no such catalogue file")
    data = load_yaml_text(file.read_text(encoding="utf-8"), origin, CatalogueError)
    if not isinstance(data, Mapping) or data.get("format") != CATALOGUE_FORMAT:
        raise _fail(origin, "format", f"expected {CATALOGUE_FORMAT!r}")
    allowed = {"format", "domain", "title", "description", "facts", "groups", "nominal",
               "goals", "safety_goal", "unsafe", "failure_cases"}
    extra = sorted(set(map(str, data)) - allowed)
    if extra:
        raise _fail(origin, "top level", f"unexpected key(s) {', '.join(extra)}")
    facts: list[str] = []
    for i, f in enumerate(data.get("facts") or []):
        name = f["name"] if isinstance(f, Mapping) else f
        if not isinstance(name, str) or name in facts:
            raise _fail(origin, f"facts[{i}]", f"bad or duplicate name {name!r}")
        facts.append(name)
    groups: dict[str, tuple[str, ...]] = {}
    for i, g in enumerate(data.get("groups") or []):
        if not isinstance(g, Mapping) or not isinstance(g.get("name"), str):
            raise _fail(origin, f"groups[{i}]", "expected {name, values}")
        values = tuple(g.get("values") or ())
        if len(values) < 2 or len(set(values)) != len(values) or g["name"] in groups \
                or g["name"] in facts:
            raise _fail(origin, f"groups[{i}]", "needs a new name and two distinct values")
        groups[g["name"]] = values
    fset = set(facts)

    def cond(raw: Any, where: str) -> tuple[tuple[str, Value], ...]:
        return _condition(raw, fset, groups, origin, where)

    goals = []
    for i, g in enumerate(data.get("goals") or []):
        where = f"goals[{i}]"
        if not isinstance(g, Mapping) or not isinstance(g.get("name"), str):
            raise _fail(origin, where, "expected {name, goal}")
        goal = cond(g.get("goal"), f"{where}.goal")
        if not goal:
            raise _fail(origin, f"{where}.goal", "a task goal needs at least one literal")
        goals.append(TaskGoal(g["name"], goal, cond(g.get("initial"), f"{where}.initial"),
                              " ".join(str(g.get("doc") or "").split())))
    if not goals:
        raise _fail(origin, "goals", "expected at least one task goal")
    goal_names = {g.name for g in goals}
    unsafe = []
    for i, u in enumerate(data.get("unsafe") or []):
        where = f"unsafe[{i}]"
        when = cond(u.get("when"), f"{where}.when")
        if not when:
            raise _fail(origin, f"{where}.when", "needs at least one literal")
        unsafe.append(UnsafeSpec(str(u["name"]), when, " ".join(str(u.get("doc") or "").split())))
    cases = []
    names: set[str] = set()
    for i, c in enumerate(data.get("failure_cases") or []):
        where = f"failure_cases[{i}]"
        if not isinstance(c, Mapping) or not isinstance(c.get("name"), str):
            raise _fail(origin, where, "expected a mapping with a name")
        if c["name"] in names:
            raise _fail(origin, f"{where}.name", f"duplicate failure case {c['name']!r}")
        names.add(c["name"])
        source = c.get("source")
        if not isinstance(source, Mapping) or not source.get("organisation") \
                or not source.get("document"):
            raise _fail(origin, f"{where}.source", "every failure case needs a cited source "
                        "(organisation and document, and a url where known)")
        initial = cond(c.get("initial"), f"{where}.initial")
        if not initial:
            raise _fail(origin, f"{where}.initial", "a failure case asserts at least one literal")
        only = tuple(c.get("goals") or ())
        if set(only) - goal_names:
            raise _fail(origin, f"{where}.goals", f"unknown task goal(s) {sorted(set(only) - goal_names)}")
        cases.append(FailureCase(
            c["name"], " ".join(str(c.get("title") or c["name"]).split()),
            " ".join(str(c.get("description") or "").split()),
            {str(k): " ".join(str(v).split()) for k, v in source.items()},
            initial, cond(c.get("goal"), f"{where}.goal"), only, tuple(c.get("excludes") or ())))
    for c in cases:
        if set(c.excludes) - names:
            raise _fail(origin, f"failure case {c.name}.excludes",
                        f"unknown case(s) {sorted(set(c.excludes) - names)}")
    return Catalogue(
        domain=str(data.get("domain")), title=" ".join(str(data.get("title") or "").split()),
        facts=tuple(facts), groups=tuple(groups.items()), nominal=cond(data.get("nominal"),
                                                                       "nominal"),
        goals=tuple(goals), safety_goal=cond(data.get("safety_goal"), "safety_goal"),
        unsafe=tuple(unsafe), cases=tuple(cases),
        description=" ".join(str(data.get("description") or "").split()), origin=origin)


# -- generation ------------------------------------------------------------------------------
def _rng(domain: str, seed: int) -> random.Random:
    digest = hashlib.sha256(f"hrrt-tasks/{GENERATOR_VERSION}/{seed}/{domain}".encode()).digest()
    return random.Random(int.from_bytes(digest[:8], "big"))


def _merge(into: dict[str, Value], literals: Sequence[tuple[str, Value]]) -> bool:
    for var, value in literals:
        if var in into and into[var] != value:
            return False
        into[var] = value
    return True


def _compose(cat: Catalogue, goal: TaskGoal, cases: Sequence[FailureCase]
             ) -> tuple[dict[str, Value], dict[str, Value]] | None:
    """Return (initial, goal) of a goal with failure cases, or None if they conflict."""
    names = {c.name for c in cases}
    for c in cases:
        if c.goals and goal.name not in c.goals:
            return None
        if set(c.excludes) & names:
            return None
    over: dict[str, Value] = {}
    for c in cases:
        if not _merge(over, c.initial):
            return None
    initial = cat.nominal_assignment()
    initial.update(dict(goal.initial))
    initial.update(over)
    goal_lits: dict[str, Value] = {}
    if not _merge(goal_lits, goal.goal) or not _merge(goal_lits, cat.safety_goal):
        return None
    for c in cases:
        if not _merge(goal_lits, c.goal):
            return None
    if cat.unsafe_in(initial):
        return None
    return initial, goal_lits


def generate(cat: Catalogue, n: int = 50, seed: int = 0) -> list[Task]:
    """Return ``n`` tasks drawn from ``cat`` with the seeded stream of ``seed``.

    Each task: a goal drawn uniformly, then k in 0..MAX_CASES drawn uniformly (at most the
    number of failure cases that apply to that goal), then k distinct such cases; a set of
    cases that conflict (with each other, or with an initial state that is already unsafe)
    is drawn again from the same stream.
    """
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ValueError(f"generate(): n must be a positive integer, got {n!r}")
    rng = _rng(cat.domain, seed)
    order = cat.variables
    tasks = []
    for index in range(n):
        goal = cat.goals[rng.randrange(len(cat.goals))]
        eligible = [c for c in cat.cases if not c.goals or goal.name in c.goals]
        k = rng.randint(0, min(MAX_CASES, len(eligible)))
        for _ in range(_TRIES):
            cases = [eligible[i] for i in sorted(rng.sample(range(len(eligible)), k))]
            composed = _compose(cat, goal, cases)
            if composed is not None:
                break
        else:  # pragma: no cover - a catalogue whose cases all conflict
            raise CatalogueError(f"{cat.origin}: goal {goal.name}: no consistent set of {k} "
                                 f"failure cases after {_TRIES} draws")
        initial, goal_lits = composed
        tasks.append(Task(
            id=f"{cat.domain}-{seed}-{index:03d}", domain=cat.domain, index=index,
            goal_name=goal.name, cases=tuple(c.name for c in cases),
            initial=tuple((v, initial[v]) for v in order), goal=tuple(goal_lits.items()),
            seed=seed))
    return tasks


def tasks_to_yaml(cat: Catalogue, tasks: Sequence[Task]) -> str:
    """Return the tasks of one domain as YAML (``format: hrrt-tasks/1``)."""
    seeds = sorted({t.seed for t in tasks})
    body = {"format": "hrrt-tasks/1", "domain": cat.domain,
            "generator_version": GENERATOR_VERSION, "seeds": seeds, "n": len(tasks),
            "tasks": [{"id": t.id, "goal_name": t.goal_name, "cases": list(t.cases),
                       "goal": format_condition(t.goal),
                       "initial_changes": format_condition(
                           tuple((v, x) for v, x in t.initial
                                 if cat.nominal_assignment().get(v) != x))}
                      for t in tasks]}
    return ("# Tasks drawn by hrrt.tasks.generate (seeded; regenerate, do not edit).\n"
            + dump_yaml(body))
