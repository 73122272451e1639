"""Load and validate the hazard knowledge of an HRRT environment.

An environment file (YAML) holds the environment name, the robot, a ``source`` text, the
mitigating actions with their autonomy levels (most to least autonomous) and the hazards
with their likelihood and consequence (1-5), consequence states, operator label and
single-hazard mitigation.  The two published environments ship as package data
(see :func:`list_environments`); any other file can be loaded by path.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Mapping, Sequence

import yaml

__all__ = [
    "EnvironmentKnowledge",
    "Hazard",
    "KnowledgeError",
    "MitigatingAction",
    "RESERVED_ACTIONS",
    "knowledge_from_dict",
    "list_environments",
    "load_environment",
]

#: Decision names used by the safety layer itself; a knowledge file may not define them.
RESERVED_ACTIONS = frozenset({"continue_task", "hold"})

_NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$")
_SCALE = range(1, 6)


class KnowledgeError(ValueError):
    """Raise when an environment file or knowledge mapping is missing or invalid."""


@dataclass(frozen=True)
class MitigatingAction:
    """A mitigating action and its autonomy level (1 = fully autonomous, 0 = none)."""

    name: str
    autonomy: float


@dataclass(frozen=True)
class Hazard:
    """A hazard (risky condition) of the environment's hazard table."""

    name: str
    likelihood: int
    consequence: int
    consequence_states: tuple[str, ...]
    label: str
    mitigation: str
    source: str = ""  # where this hazard came from, when not the environment's source

    @property
    def risk(self) -> float:
        """Return the normalised risk (L/5) * (C/5) of the hazard."""
        return (self.likelihood / 5.0) * (self.consequence / 5.0)


@dataclass(frozen=True)
class EnvironmentKnowledge:
    """The validated hazard knowledge of one environment.

    ``actions`` are ordered from the most to the least autonomous (ties keep file order);
    ``hazards`` keep the file order, which also fixes the RMAUM feature order.
    """

    environment: str
    robot: str
    hazards: tuple[Hazard, ...]
    actions: tuple[MitigatingAction, ...]
    source: str

    @property
    def hazard_names(self) -> tuple[str, ...]:
        """Return the hazard names in knowledge order."""
        return tuple(h.name for h in self.hazards)

    @property
    def action_names(self) -> tuple[str, ...]:
        """Return the action names, most autonomous first."""
        return tuple(a.name for a in self.actions)

    @property
    def max_likelihood(self) -> int:
        """Return the largest likelihood of any hazard of the environment."""
        return max(h.likelihood for h in self.hazards)

    def hazard(self, name: str) -> Hazard:
        """Return the hazard called ``name``; raise KeyError if there is none."""
        for h in self.hazards:
            if h.name == name:
                return h
        raise KeyError(f"unknown hazard {name!r} in environment {self.environment!r}")

    def action(self, name: str) -> MitigatingAction:
        """Return the mitigating action called ``name``; raise KeyError if there is none."""
        for a in self.actions:
            if a.name == name:
                return a
        raise KeyError(f"unknown action {name!r} in environment {self.environment!r}")

    def least_autonomous(self, names: Sequence[str] | None = None) -> MitigatingAction:
        """Return the least autonomous action among ``names`` (all actions when None).

        Ties in autonomy are broken by action order: the action listed later (the list
        runs from the most to the least autonomous) wins.
        """
        pool = self.actions if names is None else tuple(self.action(n) for n in names)
        if not pool:
            raise ValueError("least_autonomous() needs at least one action")
        order = {a.name: i for i, a in enumerate(self.actions)}
        return min(pool, key=lambda a: (a.autonomy, -order[a.name]))

    def to_dict(self) -> dict[str, Any]:
        """Return the knowledge as a plain, JSON/YAML-serialisable mapping."""
        return {
            "environment": self.environment,
            "robot": self.robot,
            "source": self.source,
            "actions": [{"name": a.name, "autonomy": a.autonomy} for a in self.actions],
            "hazards": [
                {
                    "name": h.name,
                    "label": h.label,
                    "likelihood": h.likelihood,
                    "consequence": h.consequence,
                    "consequence_states": list(h.consequence_states),
                    "mitigation": h.mitigation,
                    **({"source": h.source} if h.source else {}),
                }
                for h in self.hazards
            ],
        }


def _env_dir() -> Any:
    return resources.files("hrrt").joinpath("environments")


def list_environments() -> list[str]:
    """Return the names of the environments shipped with the package, sorted."""
    return sorted(
        entry.name[: -len(".yaml")]
        for entry in _env_dir().iterdir()
        if entry.name.endswith(".yaml")
    )


def load_environment(name_or_path: str | os.PathLike[str]) -> EnvironmentKnowledge:
    """Load and validate the knowledge of a shipped environment name or a YAML file path.

    Raise KnowledgeError (a ValueError) naming the file and the field at fault, with the
    line number for malformed YAML, and TypeError when the argument is not a str or path.
    """
    if not isinstance(name_or_path, (str, os.PathLike)):
        raise TypeError(
            f"load_environment() expects an environment name or a path, "
            f"got {type(name_or_path).__name__}: {name_or_path!r}"
        )
    text_name = os.fspath(name_or_path)
    if isinstance(name_or_path, str) and text_name in list_environments():
        resource = _env_dir().joinpath(f"{text_name}.yaml")
        label = f"{text_name}.yaml (package data)"
        text = resource.read_text(encoding="utf-8")
    else:
        path = Path(text_name)
        if not path.is_file():
            raise KnowledgeError(
                f"unknown environment {text_name!r}: not a shipped environment "
                f"({', '.join(list_environments())}) and no such file"
            )
        label = str(path)
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise KnowledgeError(f"{label}: cannot read the file: {exc}") from exc
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "unknown line"
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise KnowledgeError(f"{label}: malformed YAML at {where}: {problem}") from exc
    return knowledge_from_dict(data, label)


def _fail(origin: str, field: str, message: str) -> KnowledgeError:
    return KnowledgeError(f"{origin}: {field}: {message}")


def _name(value: Any, origin: str, field: str) -> str:
    if not isinstance(value, str) or not _NAME_RE.match(value):
        raise _fail(
            origin, field,
            f"expected a lower_snake_case name (letters, digits, _), got {value!r}",
        )
    return value


def _text(value: Any, origin: str, field: str) -> str:
    if not isinstance(value, str) or not value.strip():
        raise _fail(origin, field, f"expected a non-empty string, got {value!r}")
    return value.strip()


def _scale(value: Any, origin: str, field: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value not in _SCALE:
        raise _fail(origin, field, f"expected an integer in 1..5, got {value!r}")
    return int(value)


def _mapping(value: Any, origin: str, field: str) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise _fail(origin, field, f"expected a mapping, got {type(value).__name__}")
    return value


def _list(value: Any, origin: str, field: str) -> list[Any]:
    if not isinstance(value, list) or not value:
        raise _fail(origin, field, f"expected a non-empty list, got {value!r}")
    return value


def _check_keys(entry: Mapping[str, Any], required: set[str], origin: str, field: str) -> None:
    missing = sorted(required - set(entry))
    if missing:
        raise _fail(origin, field, f"missing key(s) {', '.join(missing)}")
    extra = sorted(set(entry) - required)
    if extra:
        raise _fail(origin, field, f"unexpected key(s) {', '.join(map(str, extra))}")


def knowledge_from_dict(data: Any, origin: str = "<knowledge>") -> EnvironmentKnowledge:
    """Validate a knowledge mapping (as read from YAML or JSON) and build the knowledge.

    ``origin`` names the file (or other source) in error messages.  Raise KnowledgeError
    naming the field at fault.
    """
    top = _mapping(data, origin, "top level")
    _check_keys(top, {"environment", "robot", "source", "actions", "hazards"}, origin,
                "top level")
    environment = _name(top["environment"], origin, "environment")
    robot = _text(top["robot"], origin, "robot")
    source = _text(top["source"], origin, "source")

    actions: list[MitigatingAction] = []
    for i, raw in enumerate(_list(top["actions"], origin, "actions")):
        field = f"actions[{i}]"
        entry = _mapping(raw, origin, field)
        _check_keys(entry, {"name", "autonomy"}, origin, field)
        name = _name(entry["name"], origin, f"{field}.name")
        if name in RESERVED_ACTIONS:
            raise _fail(origin, f"{field}.name",
                        f"{name!r} is reserved for the safety layer, not a mitigating action")
        if any(a.name == name for a in actions):
            raise _fail(origin, f"{field}.name", f"duplicate action name {name!r}")
        autonomy = entry["autonomy"]
        if (isinstance(autonomy, bool) or not isinstance(autonomy, (int, float))
                or not math.isfinite(autonomy) or not 0.0 <= autonomy <= 1.0):
            raise _fail(origin, f"{field}.autonomy",
                        f"expected a number in [0, 1], got {autonomy!r}")
        actions.append(MitigatingAction(name, float(autonomy)))
    action_names = {a.name for a in actions}

    hazards: list[Hazard] = []
    keys = {"name", "label", "likelihood", "consequence", "consequence_states", "mitigation"}
    for i, raw in enumerate(_list(top["hazards"], origin, "hazards")):
        field = f"hazards[{i}]"
        entry = _mapping(raw, origin, field)
        _check_keys(entry, keys | ({"source"} & set(entry)), origin, field)
        name = _name(entry["name"], origin, f"{field}.name")
        if any(h.name == name for h in hazards):
            raise _fail(origin, f"{field}.name", f"duplicate hazard name {name!r}")
        states_raw = _list(entry["consequence_states"], origin, f"{field}.consequence_states")
        states = tuple(
            _name(s, origin, f"{field}.consequence_states[{j}]") for j, s in enumerate(states_raw)
        )
        mitigation = _name(entry["mitigation"], origin, f"{field}.mitigation")
        if mitigation not in action_names:
            raise _fail(origin, f"{field}.mitigation",
                        f"unknown mitigating action {mitigation!r} (known: "
                        f"{', '.join(a.name for a in actions)})")
        hazards.append(Hazard(
            name=name,
            likelihood=_scale(entry["likelihood"], origin, f"{field}.likelihood"),
            consequence=_scale(entry["consequence"], origin, f"{field}.consequence"),
            consequence_states=states,
            label=_text(entry["label"], origin, f"{field}.label"),
            mitigation=mitigation,
            source=_text(entry["source"], origin, f"{field}.source") if "source" in entry else "",
        ))

    order = {a.name: i for i, a in enumerate(actions)}
    ranked = tuple(sorted(actions, key=lambda a: (-a.autonomy, order[a.name])))
    return EnvironmentKnowledge(environment, robot, tuple(hazards), ranked, source)
