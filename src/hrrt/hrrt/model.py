"""Load, validate and write the red-teamed model M = (S, A) of the HRRT method.

A model file (YAML, ``format: hrrt-model/1``) holds the state variables (boolean
``facts`` and ``groups`` of mutually exclusive values), the ``initial`` states and the
``goal``, the ``actions`` with their preconditions and add/delete/set effects, the
``unsafe`` conditions, the ``hazards`` (likelihood and consequence 1-5, consequence
states), the ``mitigations`` with their autonomy levels, free-text ``knowledge`` with its
source, and the ``history`` of red-teaming edits that produced it.  ``models/hrrt/README.md``
describes every field.

A *condition* (a precondition, an unsafe condition, a goal, a partial state) is a mapping
from state variable to value: ``true``/``false`` for a fact, one of the values for a group.
Facts not named in an initial state are false; groups not named take their first value.

:func:`load_model` validates a file; every error is a :class:`ModelError` (a ValueError)
whose message names the file and the field, with the line number for malformed YAML.
The library never imports rclpy.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field, replace
from functools import cached_property
from pathlib import Path
from typing import Any, Iterator, Mapping, Sequence, Union

import yaml

__all__ = [
    "AGENTS",
    "ACTION_KINDS",
    "Action",
    "Condition",
    "Fact",
    "FORMAT",
    "Group",
    "Hazard",
    "HistoryEntry",
    "InitialState",
    "Knowledge",
    "Mitigation",
    "Model",
    "ModelError",
    "UNSAFE_CATEGORIES",
    "UnsafeCondition",
    "Value",
    "dump_yaml",
    "format_condition",
    "format_literal",
    "load_model",
    "load_yaml_text",
    "model_from_dict",
]

#: The value of the ``format`` key of a model file.
FORMAT = "hrrt-model/1"
#: Who performs an action: the robot, a human (e.g. the astronaut) or the environment.
AGENTS = ("robot", "human", "environment")
#: What an action is for: the task, a validation (check) or a contingency.
ACTION_KINDS = ("task", "validation", "contingency")
#: What an unsafe condition endangers: people/equipment (safety) or the task.
UNSAFE_CATEGORIES = ("safety", "task")

Value = Union[bool, str]
#: An ordered, duplicate-free sequence of (state variable, value) pairs.
Condition = tuple[tuple[str, Value], ...]

_NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$")
_SCALE = range(1, 6)
_TOP_KEYS = (
    "format", "name", "description", "domain", "robot", "facts", "groups", "initial", "goal",
    "actions", "unsafe", "hazards", "mitigations", "knowledge", "history",
)
_REQUIRED_TOP = ("format", "name", "initial", "actions")


class ModelError(ValueError):
    """Raise when a model file or mapping is missing, malformed or inconsistent."""


@dataclass(frozen=True)
class Fact:
    """A boolean state variable (false unless an initial state or an effect makes it true)."""

    name: str
    doc: str = ""


@dataclass(frozen=True)
class Group:
    """A state variable with mutually exclusive values (exactly one holds at a time)."""

    name: str
    values: tuple[str, ...]
    doc: str = ""


@dataclass(frozen=True)
class InitialState:
    """A named initial state: the explicit assignments (others take their defaults)."""

    name: str
    state: Condition


@dataclass(frozen=True)
class Action:
    """An action: precondition and effects (``add``/``delete`` facts, ``sets`` groups)."""

    name: str
    pre: Condition = ()
    add: tuple[str, ...] = ()
    delete: tuple[str, ...] = ()
    sets: Condition = ()
    agent: str = "robot"
    kind: str = "task"
    checks: tuple[str, ...] = ()
    trigger: str | None = None
    doc: str = ""

    @cached_property
    def effects(self) -> Condition:
        """Return the post-literals of the action: added, deleted, then set variables."""
        return (tuple((f, True) for f in self.add) + tuple((f, False) for f in self.delete)
                + self.sets)

    @property
    def changed(self) -> tuple[str, ...]:
        """Return the state variables the action's effects name, in effect order."""
        return tuple(var for var, _ in self.effects)


@dataclass(frozen=True)
class UnsafeCondition:
    """A partial state marked unsafe: every state that satisfies ``when`` is unsafe."""

    name: str
    when: Condition
    category: str = "safety"
    doc: str = ""


@dataclass(frozen=True)
class Hazard:
    """A hazard of the hazard table: likelihood and consequence (1-5), consequence states."""

    name: str
    likelihood: int
    consequence: int
    consequence_states: tuple[str, ...]
    label: str = ""
    condition: Condition = ()
    mitigation: str | None = None

    @property
    def risk(self) -> float:
        """Return the normalised risk (L/5) * (C/5) of the hazard."""
        return (self.likelihood / 5.0) * (self.consequence / 5.0)


@dataclass(frozen=True)
class Mitigation:
    """A mitigating action and its autonomy level (1 = fully autonomous, 0 = none)."""

    name: str
    autonomy: float
    doc: str = ""


@dataclass(frozen=True)
class Knowledge:
    """A piece of free-text knowledge and where it comes from."""

    text: str
    source: str


@dataclass(frozen=True)
class HistoryEntry:
    """The provenance of one red-teaming edit applied to an earlier hypothesis."""

    iteration: int
    kind: str
    target: str
    summary: str
    question: str
    subject: str
    member: str
    approved_by: str


@dataclass(frozen=True)
class Model:
    """A validated model M = (S, A); build it with :func:`model_from_dict` or :func:`load_model`."""

    name: str
    initial: tuple[InitialState, ...]
    actions: tuple[Action, ...]
    facts: tuple[Fact, ...] = ()
    groups: tuple[Group, ...] = ()
    goal: Condition = ()
    unsafe: tuple[UnsafeCondition, ...] = ()
    hazards: tuple[Hazard, ...] = ()
    mitigations: tuple[Mitigation, ...] = ()
    knowledge: tuple[Knowledge, ...] = ()
    history: tuple[HistoryEntry, ...] = ()
    description: str = ""
    domain: str = ""
    robot: str = ""
    origin: str = field(default="<model>", compare=False)

    # -- look-ups -----------------------------------------------------------------------
    @property
    def variables(self) -> tuple[str, ...]:
        """Return the state-variable names: facts first, then groups, in file order."""
        return tuple(f.name for f in self.facts) + tuple(g.name for g in self.groups)

    def fact(self, name: str) -> Fact | None:
        """Return the fact called ``name``, or None."""
        return next((f for f in self.facts if f.name == name), None)

    def group(self, name: str) -> Group | None:
        """Return the group called ``name``, or None."""
        return next((g for g in self.groups if g.name == name), None)

    def action(self, name: str) -> Action | None:
        """Return the action called ``name``, or None."""
        return next((a for a in self.actions if a.name == name), None)

    def unsafe_condition(self, name: str) -> UnsafeCondition | None:
        """Return the unsafe condition called ``name``, or None."""
        return next((u for u in self.unsafe if u.name == name), None)

    def hazard(self, name: str) -> Hazard | None:
        """Return the hazard called ``name``, or None."""
        return next((h for h in self.hazards if h.name == name), None)

    def initial_assignment(self, initial: InitialState) -> dict[str, Value]:
        """Return the full assignment of ``initial``: explicit values completed by defaults."""
        full: dict[str, Value] = {f.name: False for f in self.facts}
        full.update({g.name: g.values[0] for g in self.groups})
        full.update(dict(initial.state))
        return {var: full[var] for var in self.variables}

    def safety_relevant(self) -> tuple[str, ...]:
        """Return the variables in an unsafe condition or a hazard's consequence states."""
        seen: dict[str, None] = {}
        for u in self.unsafe:
            seen.update((var, None) for var, _ in u.when)
        for h in self.hazards:
            seen.update((var, None) for var in h.consequence_states)
        return tuple(seen)

    def validation_actions(self) -> tuple[Action, ...]:
        """Return the actions of kind ``validation``."""
        return tuple(a for a in self.actions if a.kind == "validation")

    # -- serialisation ------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """Return the model as a plain mapping in file layout (the inverse of model_from_dict)."""
        out: dict[str, Any] = {"format": FORMAT, "name": self.name}
        for key in ("description", "domain", "robot"):
            if getattr(self, key):
                out[key] = getattr(self, key)
        if self.facts:
            out["facts"] = [_drop_empty({"name": f.name, "doc": f.doc}) for f in self.facts]
        if self.groups:
            out["groups"] = [_drop_empty({"name": g.name, "values": list(g.values),
                                          "doc": g.doc}) for g in self.groups]
        out["initial"] = [{"name": i.name, "state": dict(i.state)} for i in self.initial]
        if self.goal:
            out["goal"] = dict(self.goal)
        out["actions"] = [_action_dict(a) for a in self.actions]
        if self.unsafe:
            out["unsafe"] = [
                _drop_empty({"name": u.name, "when": dict(u.when), "category": u.category,
                             "doc": u.doc}) for u in self.unsafe
            ]
        if self.hazards:
            out["hazards"] = [
                _drop_empty({
                    "name": h.name, "label": h.label, "likelihood": h.likelihood,
                    "consequence": h.consequence,
                    "consequence_states": list(h.consequence_states),
                    "condition": dict(h.condition), "mitigation": h.mitigation,
                }) for h in self.hazards
            ]
        if self.mitigations:
            out["mitigations"] = [_drop_empty({"name": m.name, "autonomy": m.autonomy,
                                               "doc": m.doc}) for m in self.mitigations]
        if self.knowledge:
            out["knowledge"] = [{"text": k.text, "source": k.source} for k in self.knowledge]
        if self.history:
            out["history"] = [
                {"iteration": h.iteration, "kind": h.kind, "target": h.target,
                 "summary": h.summary, "question": h.question, "subject": h.subject,
                 "member": h.member, "approved_by": h.approved_by}
                for h in self.history
            ]
        return out

    def to_yaml(self, header: str | None = None) -> str:
        """Return the model as deterministic YAML text (``header`` becomes # comment lines)."""
        text = dump_yaml(_flow_conditions(self.to_dict()))
        if header:
            lines = "".join(f"# {line}".rstrip() + "\n" for line in header.splitlines())
            text = lines + text
        return text

    def save(self, path: str | os.PathLike[str], header: str | None = None) -> Path:
        """Write the model as YAML to ``path`` (parents created) and return the path."""
        target = Path(path)
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(self.to_yaml(header), encoding="utf-8")
        return target

    def with_history(self, entries: Sequence[HistoryEntry]) -> "Model":
        """Return a copy with ``entries`` appended to the history."""
        return replace(self, history=self.history + tuple(entries))


def _drop_empty(entry: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in entry.items() if v not in ("", None, [], {}, ())}


def _action_dict(a: Action) -> dict[str, Any]:
    out: dict[str, Any] = {"name": a.name}
    if a.doc:
        out["doc"] = a.doc
    if a.agent != "robot":
        out["agent"] = a.agent
    if a.kind != "task":
        out["kind"] = a.kind
    if a.checks:
        out["checks"] = list(a.checks)
    if a.trigger:
        out["trigger"] = a.trigger
    out["pre"] = dict(a.pre)
    if a.add:
        out["add"] = list(a.add)
    if a.delete:
        out["delete"] = list(a.delete)
    if a.sets:
        out["set"] = dict(a.sets)
    return out


# -- YAML --------------------------------------------------------------------------------
class _UniqueKeyLoader(yaml.SafeLoader):
    """A safe YAML loader that rejects duplicate mapping keys (PyYAML keeps the last one)."""


def _construct_unique_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode,
                              deep: bool = False) -> dict[Any, Any]:
    loader.flatten_mapping(node)
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        try:
            hash(key)
        except TypeError:
            raise yaml.constructor.ConstructorError(
                "while constructing a mapping", node.start_mark,
                "found an unhashable key", key_node.start_mark) from None
        if key in seen:
            raise yaml.constructor.ConstructorError(
                "while constructing a mapping", node.start_mark,
                f"duplicate key {key!r} (first at line {seen[key] + 1})", key_node.start_mark)
        seen[key] = key_node.start_mark.line
    return loader.construct_mapping(node, deep=deep)


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG,
                                 _construct_unique_mapping)


def load_yaml_text(text: str, origin: str, error: type[ValueError] = ModelError) -> Any:
    """Parse YAML ``text`` (duplicate keys rejected); raise ``error`` with the line number."""
    try:
        return yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 (a SafeLoader subclass)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "unknown line"
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise error(f"{origin}: malformed YAML at {where}: {problem}") from exc


class _Flow(dict):  # type: ignore[type-arg]
    """A mapping written in YAML flow style ({a: b})."""


class _FlowList(list):  # type: ignore[type-arg]
    """A list written in YAML flow style ([a, b])."""


class _Dumper(yaml.SafeDumper):
    """A safe dumper without aliases that writes _Flow/_FlowList in flow style."""

    def ignore_aliases(self, data: Any) -> bool:  # noqa: D102 - yaml hook
        return True

    def increase_indent(self, flow: bool = False, indentless: bool = False) -> Any:  # noqa: D102
        return super().increase_indent(flow, False)


_Dumper.add_representer(
    _Flow, lambda d, data: d.represent_mapping("tag:yaml.org,2002:map", data.items(),
                                               flow_style=True))
_Dumper.add_representer(
    _FlowList, lambda d, data: d.represent_sequence("tag:yaml.org,2002:seq", data,
                                                    flow_style=True))


def dump_yaml(data: Any) -> str:
    """Return ``data`` as deterministic block-style YAML (key order kept, no aliases)."""
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, default_flow_style=False,
                     allow_unicode=True, width=96)


_FLOW_KEYS = {"state", "goal", "pre", "set", "when", "condition", "values", "add", "delete",
              "checks", "consequence_states"}


def _flow_conditions(data: Any, key: str | None = None) -> Any:
    if isinstance(data, dict):
        if key in _FLOW_KEYS:
            return _Flow(data)
        return {k: _flow_conditions(v, k) for k, v in data.items()}
    if isinstance(data, list):
        if key in _FLOW_KEYS and all(isinstance(v, (str, int, float, bool)) for v in data):
            return _FlowList(data)
        return [_flow_conditions(v) for v in data]
    return data


# -- loading and validation -----------------------------------------------------------------
def load_model(path: str | os.PathLike[str]) -> Model:
    """Load and validate the model file at ``path``.

    Raise ModelError (a ValueError) naming the file and the field at fault, with the line
    number for malformed YAML, and TypeError when ``path`` is not a str or path.
    """
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"load_model() expects a path, got {type(path).__name__}: {path!r}")
    file = Path(path)
    label = str(file)
    if not file.is_file():
        raise ModelError(f"{label}: no such model file")
    try:
        text = file.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ModelError(f"{label}: cannot read the file: {exc}") from exc
    return model_from_dict(load_yaml_text(text, label), label)


def _fail(origin: str, where: str, message: str) -> ModelError:
    return ModelError(f"{origin}: {where}: {message}")


def _name(value: Any, origin: str, where: str) -> str:
    if not isinstance(value, str) or not _NAME_RE.match(value):
        hint = (" (YAML reads unquoted yes/no/on/off as booleans: quote the name)"
                if isinstance(value, bool) else "")
        raise _fail(origin, where,
                    f"expected a lower_snake_case name (letters, digits, _), got {value!r}{hint}")
    return value


def _text(value: Any, origin: str, where: str, *, optional: bool = False) -> str:
    if value is None and optional:
        return ""
    if not isinstance(value, str) or (not optional and not value.strip()):
        raise _fail(origin, where, f"expected a {'' if optional else 'non-empty '}string, "
                                   f"got {value!r}")
    return " ".join(value.split())


def _mapping(value: Any, origin: str, where: str) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise _fail(origin, where, f"expected a mapping, got {type(value).__name__}")
    return value


def _list(value: Any, origin: str, where: str, *, empty_ok: bool = True) -> list[Any]:
    if value is None and empty_ok:
        return []
    if not isinstance(value, list) or (not empty_ok and not value):
        kind = "list" if empty_ok else "non-empty list"
        raise _fail(origin, where, f"expected a {kind}, got {value!r}")
    return value


def _keys(entry: Mapping[str, Any], allowed: Sequence[str], required: Sequence[str],
          origin: str, where: str) -> None:
    missing = [k for k in required if k not in entry]
    if missing:
        raise _fail(origin, where, f"missing key(s) {', '.join(missing)}")
    extra = sorted(str(k) for k in entry if k not in allowed)
    if extra:
        raise _fail(origin, where, f"unexpected key(s) {', '.join(extra)} "
                                   f"(allowed: {', '.join(allowed)})")


def _label(entry: Any) -> str:
    if isinstance(entry, Mapping) and isinstance(entry.get("name"), str):
        return f" ({entry['name']})"
    return ""


class _Scope:
    """The state variables of a model being validated, for checking names and values."""

    def __init__(self, facts: Sequence[Fact], groups: Sequence[Group], origin: str) -> None:
        self.facts = {f.name for f in facts}
        self.groups = {g.name: g.values for g in groups}
        self.group_sets = {g.name: frozenset(g.values) for g in groups}
        self.origin = origin

    def known(self) -> str:
        names = sorted(self.facts | set(self.groups))
        return ", ".join(names) if names else "none"

    def variable(self, var: Any, where: str) -> str:
        name = _name(var, self.origin, where)
        if name not in self.facts and name not in self.groups:
            raise _fail(self.origin, where,
                        f"undefined state {name!r} (defined: {self.known()})")
        return name

    def fact(self, var: Any, where: str) -> str:
        name = self.variable(var, where)
        if name in self.groups:
            raise _fail(self.origin, where,
                        f"{name!r} is a group of values, not a fact: use 'set' or a condition")
        return name

    def group(self, var: Any, where: str) -> str:
        name = self.variable(var, where)
        if name in self.facts:
            raise _fail(self.origin, where,
                        f"{name!r} is a fact, not a group: use 'add' or 'delete'")
        return name

    def value(self, var: str, value: Any, where: str) -> Value:
        if var in self.facts:
            if not isinstance(value, bool):
                raise _fail(self.origin, where,
                            f"fact {var!r} takes true or false, got {value!r}")
            return value
        values = self.groups[var]
        if isinstance(value, bool) or value not in self.group_sets[var]:
            hint = (" (YAML reads unquoted yes/no/on/off as booleans: quote the value)"
                    if isinstance(value, bool) else "")
            raise _fail(self.origin, where,
                        f"group {var!r} takes one of {', '.join(values)}, got {value!r}{hint}")
        return str(value)

    def condition(self, raw: Any, where: str, *, groups_only: bool = False) -> Condition:
        if raw is None:
            return ()
        entries = _mapping(raw, self.origin, where)
        out = []
        for var, value in entries.items():
            here = f"{where}.{var}"
            name = self.group(var, here) if groups_only else self.variable(var, here)
            out.append((name, self.value(name, value, here)))
        return tuple(out)

    def facts_list(self, raw: Any, where: str) -> tuple[str, ...]:
        out: list[str] = []
        for j, var in enumerate(_list(raw, self.origin, where)):
            name = self.fact(var, f"{where}[{j}]")
            if name in out:
                raise _fail(self.origin, f"{where}[{j}]", f"{name!r} is listed twice")
            out.append(name)
        return tuple(out)

    def variables_list(self, raw: Any, where: str, *, empty_ok: bool) -> tuple[str, ...]:
        out: list[str] = []
        for j, var in enumerate(_list(raw, self.origin, where, empty_ok=empty_ok)):
            name = self.variable(var, f"{where}[{j}]")
            if name in out:
                raise _fail(self.origin, f"{where}[{j}]", f"{name!r} is listed twice")
            out.append(name)
        return tuple(out)


def model_from_dict(data: Any, origin: str = "<model>") -> Model:
    """Validate a model mapping (as read from YAML) and build the :class:`Model`.

    ``origin`` names the file (or other source) in error messages.  Raise ModelError
    naming the field at fault: an undefined state, a contradictory effect (the same fact
    added and deleted), a duplicate name, a value out of range, a missing or unknown key.
    """
    top = _mapping(data, origin, "top level")
    _keys(top, _TOP_KEYS, _REQUIRED_TOP, origin, "top level")
    if top["format"] != FORMAT:
        raise _fail(origin, "format", f"expected {FORMAT!r}, got {top['format']!r}")
    name = _name(top["name"], origin, "name")
    description = _text(top.get("description"), origin, "description", optional=True)
    domain = ("" if top.get("domain") is None
              else _name(top.get("domain"), origin, "domain"))
    robot = _text(top.get("robot"), origin, "robot", optional=True)

    # state variables
    facts: list[Fact] = []
    groups: list[Group] = []
    state_names: dict[str, str] = {}
    for i, raw in enumerate(_list(top.get("facts"), origin, "facts")):
        where = f"facts[{i}]"
        if isinstance(raw, str):
            raw = {"name": raw}
        entry = _mapping(raw, origin, where)
        _keys(entry, ("name", "doc"), ("name",), origin, where)
        fname = _name(entry["name"], origin, f"{where}.name")
        if fname in state_names:
            raise _fail(origin, f"{where}.name",
                        f"duplicate state name {fname!r} (also {state_names[fname]})")
        state_names[fname] = where
        facts.append(Fact(fname, _text(entry.get("doc"), origin, f"{where}.doc", optional=True)))
    for i, raw in enumerate(_list(top.get("groups"), origin, "groups")):
        where = f"groups[{i}]"
        entry = _mapping(raw, origin, where)
        _keys(entry, ("name", "values", "doc"), ("name", "values"), origin, where)
        gname = _name(entry["name"], origin, f"{where}.name")
        if gname in state_names:
            raise _fail(origin, f"{where}.name",
                        f"duplicate state name {gname!r} (also {state_names[gname]})")
        state_names[gname] = where
        values: list[str] = []
        value_set: set[str] = set()
        raw_values = _list(entry["values"], origin, f"{where}.values", empty_ok=False)
        for j, value in enumerate(raw_values):
            vname = _name(value, origin, f"{where}.values[{j}]")
            if vname in value_set:
                raise _fail(origin, f"{where}.values[{j}]",
                            f"duplicate value {vname!r} of group {gname!r}")
            values.append(vname)
            value_set.add(vname)
        if len(values) < 2:
            raise _fail(origin, f"{where}.values",
                        f"group {gname!r} needs at least two values (use a fact for one)")
        groups.append(Group(gname, tuple(values),
                            _text(entry.get("doc"), origin, f"{where}.doc", optional=True)))
    if not facts and not groups:
        raise _fail(origin, "facts", "the model defines no state (no facts and no groups)")
    scope = _Scope(facts, groups, origin)

    # initial states and goal
    initial: list[InitialState] = []
    for i, raw in enumerate(_list(top["initial"], origin, "initial", empty_ok=False)):
        where = f"initial[{i}]{_label(raw)}"
        entry = _mapping(raw, origin, where)
        _keys(entry, ("name", "state"), ("name",), origin, where)
        iname = _name(entry["name"], origin, f"{where}.name")
        if any(s.name == iname for s in initial):
            raise _fail(origin, f"{where}.name", f"duplicate initial state name {iname!r}")
        initial.append(InitialState(iname, scope.condition(entry.get("state"), f"{where}.state")))
    goal = scope.condition(top.get("goal"), "goal")

    # mitigations (referenced by hazards)
    mitigations: list[Mitigation] = []
    seen_mitigations: set[str] = set()
    for i, raw in enumerate(_list(top.get("mitigations"), origin, "mitigations")):
        where = f"mitigations[{i}]{_label(raw)}"
        entry = _mapping(raw, origin, where)
        _keys(entry, ("name", "autonomy", "doc"), ("name", "autonomy"), origin, where)
        mname = _name(entry["name"], origin, f"{where}.name")
        if mname in seen_mitigations:
            raise _fail(origin, f"{where}.name", f"duplicate mitigation name {mname!r}")
        seen_mitigations.add(mname)
        autonomy = entry["autonomy"]
        if (isinstance(autonomy, bool) or not isinstance(autonomy, (int, float))
                or not math.isfinite(autonomy) or not 0.0 <= autonomy <= 1.0):
            raise _fail(origin, f"{where}.autonomy",
                        f"expected a number in [0, 1], got {autonomy!r}")
        mitigations.append(Mitigation(mname, float(autonomy),
                                      _text(entry.get("doc"), origin, f"{where}.doc",
                                            optional=True)))

    # unsafe conditions
    unsafe: list[UnsafeCondition] = []
    seen_unsafe: set[str] = set()
    for i, raw in enumerate(_list(top.get("unsafe"), origin, "unsafe")):
        where = f"unsafe[{i}]{_label(raw)}"
        entry = _mapping(raw, origin, where)
        _keys(entry, ("name", "when", "category", "doc"), ("name", "when"), origin, where)
        uname = _name(entry["name"], origin, f"{where}.name")
        if uname in seen_unsafe:
            raise _fail(origin, f"{where}.name", f"duplicate unsafe condition name {uname!r}")
        seen_unsafe.add(uname)
        when = scope.condition(entry["when"], f"{where}.when")
        if not when:
            raise _fail(origin, f"{where}.when", "an unsafe condition needs at least one state")
        category = entry.get("category", "safety")
        if category not in UNSAFE_CATEGORIES:
            raise _fail(origin, f"{where}.category",
                        f"expected one of {', '.join(UNSAFE_CATEGORIES)}, got {category!r}")
        unsafe.append(UnsafeCondition(uname, when, category,
                                      _text(entry.get("doc"), origin, f"{where}.doc",
                                            optional=True)))

    # hazards
    hazards: list[Hazard] = []
    seen_hazards: set[str] = set()
    mitigation_names = [m.name for m in mitigations]
    hazard_keys = ("name", "label", "likelihood", "consequence", "consequence_states",
                   "condition", "mitigation")
    for i, raw in enumerate(_list(top.get("hazards"), origin, "hazards")):
        where = f"hazards[{i}]{_label(raw)}"
        entry = _mapping(raw, origin, where)
        _keys(entry, hazard_keys, ("name", "likelihood", "consequence", "consequence_states"),
              origin, where)
        hname = _name(entry["name"], origin, f"{where}.name")
        if hname in seen_hazards:
            raise _fail(origin, f"{where}.name", f"duplicate hazard name {hname!r}")
        seen_hazards.add(hname)
        scales = []
        for key in ("likelihood", "consequence"):
            value = entry[key]
            if isinstance(value, bool) or not isinstance(value, int) or value not in _SCALE:
                raise _fail(origin, f"{where}.{key}", f"expected an integer in 1..5, got {value!r}")
            scales.append(int(value))
        states = scope.variables_list(entry["consequence_states"],
                                      f"{where}.consequence_states", empty_ok=False)
        for j, var in enumerate(states):
            if var not in scope.facts:
                raise _fail(origin, f"{where}.consequence_states[{j}]",
                            f"consequence state {var!r} must be a fact")
        mitigation = entry.get("mitigation")
        if mitigation is not None:
            mitigation = _name(mitigation, origin, f"{where}.mitigation")
            if mitigation not in seen_mitigations:
                raise _fail(origin, f"{where}.mitigation",
                            f"unknown mitigation {mitigation!r} (defined: "
                            f"{', '.join(mitigation_names) or 'none'})")
        hazards.append(Hazard(
            name=hname, likelihood=scales[0], consequence=scales[1],
            consequence_states=states,
            label=_text(entry.get("label"), origin, f"{where}.label", optional=True),
            condition=scope.condition(entry.get("condition"), f"{where}.condition"),
            mitigation=mitigation,
        ))

    # actions
    actions: list[Action] = []
    seen_actions: set[str] = set()
    triggers = {u.name for u in unsafe} | {h.name for h in hazards}
    action_keys = ("name", "doc", "agent", "kind", "checks", "trigger", "pre", "add", "delete",
                   "set")
    for i, raw in enumerate(_list(top["actions"], origin, "actions", empty_ok=False)):
        where = f"actions[{i}]{_label(raw)}"
        entry = _mapping(raw, origin, where)
        _keys(entry, action_keys, ("name",), origin, where)
        aname = _name(entry["name"], origin, f"{where}.name")
        if aname in seen_actions:
            raise _fail(origin, f"{where}.name", f"duplicate action name {aname!r}")
        seen_actions.add(aname)
        agent = entry.get("agent", "robot")
        if agent not in AGENTS:
            raise _fail(origin, f"{where}.agent",
                        f"expected one of {', '.join(AGENTS)}, got {agent!r}")
        kind = entry.get("kind", "task")
        if kind not in ACTION_KINDS:
            raise _fail(origin, f"{where}.kind",
                        f"expected one of {', '.join(ACTION_KINDS)}, got {kind!r}")
        pre = scope.condition(entry.get("pre"), f"{where}.pre")
        add = scope.facts_list(entry.get("add"), f"{where}.add")
        delete = scope.facts_list(entry.get("delete"), f"{where}.delete")
        for j, var in enumerate(delete):
            if var in add:
                raise _fail(origin, f"{where}.delete[{j}]",
                            f"contradictory effect: {var!r} is both added and deleted")
        sets = scope.condition(entry.get("set"), f"{where}.set", groups_only=True)
        if not (add or delete or sets):
            raise _fail(origin, where, "the action has no effect (add, delete or set)")
        checks = scope.variables_list(entry.get("checks"), f"{where}.checks", empty_ok=True)
        if kind == "validation" and not checks:
            raise _fail(origin, f"{where}.checks",
                        "a validation action must list the states it checks")
        if kind != "validation" and checks:
            raise _fail(origin, f"{where}.checks", "only a validation action checks states")
        trigger = entry.get("trigger")
        if trigger is not None:
            trigger = _name(trigger, origin, f"{where}.trigger")
            if trigger not in triggers:
                raise _fail(origin, f"{where}.trigger",
                            f"unknown unsafe condition or hazard {trigger!r}")
        if kind == "contingency" and trigger is None:
            raise _fail(origin, f"{where}.trigger",
                        "a contingency must name the unsafe condition or hazard it answers")
        actions.append(Action(
            name=aname, pre=pre, add=add, delete=delete, sets=sets, agent=agent, kind=kind,
            checks=checks, trigger=trigger,
            doc=_text(entry.get("doc"), origin, f"{where}.doc", optional=True),
        ))

    # knowledge and history
    knowledge: list[Knowledge] = []
    for i, raw in enumerate(_list(top.get("knowledge"), origin, "knowledge")):
        where = f"knowledge[{i}]"
        entry = _mapping(raw, origin, where)
        _keys(entry, ("text", "source"), ("text", "source"), origin, where)
        knowledge.append(Knowledge(_text(entry["text"], origin, f"{where}.text"),
                                   _text(entry["source"], origin, f"{where}.source")))
    history: list[HistoryEntry] = []
    history_keys = ("iteration", "kind", "target", "summary", "question", "subject", "member",
                    "approved_by")
    for i, raw in enumerate(_list(top.get("history"), origin, "history")):
        where = f"history[{i}]"
        entry = _mapping(raw, origin, where)
        _keys(entry, history_keys, history_keys, origin, where)
        iteration = entry["iteration"]
        if isinstance(iteration, bool) or not isinstance(iteration, int) or iteration < 1:
            raise _fail(origin, f"{where}.iteration",
                        f"expected a positive integer, got {iteration!r}")
        texts = [_text(entry[k], origin, f"{where}.{k}", optional=True)
                 for k in history_keys[1:]]
        history.append(HistoryEntry(iteration, *texts))

    return Model(
        name=name, initial=tuple(initial), actions=tuple(actions), facts=tuple(facts),
        groups=tuple(groups), goal=goal, unsafe=tuple(unsafe), hazards=tuple(hazards),
        mitigations=tuple(mitigations), knowledge=tuple(knowledge), history=tuple(history),
        description=description, domain=domain, robot=robot, origin=origin,
    )


# -- rendering helpers --------------------------------------------------------------------
def format_literal(var: str, value: Value) -> str:
    """Return ``var`` / ``not var`` for a fact and ``var=value`` for a group."""
    if value is True:
        return var
    if value is False:
        return f"not {var}"
    return f"{var}={value}"


def format_condition(condition: Condition | Mapping[str, Value]) -> str:
    """Return a condition as comma-separated literals (``true`` when empty)."""
    items: Iterator[tuple[str, Value]] = iter(
        condition.items() if isinstance(condition, Mapping) else condition)
    text = ", ".join(format_literal(var, value) for var, value in items)
    return text or "true"
