"""Auto-answer policies for operator requests (demos, tests, unattended runs).

A policy file maps a request to an answer, most specific first: by mitigation name, then by
request kind (help, supervision, take_over), then a default. Every answer it gives is marked
automatic in the response, and from there in the task status and the safety reports.

    default: {answer: deny, note: "no person is watching: abort safely"}
    by_kind:
      supervision: {answer: approve, note: "..."}
    by_mitigation:
      ask_human_intervention_to_proceed: {answer: deny, note: "..."}
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import yaml

ANSWERS = ('approve', 'deny', 'take_over')
KINDS = {0: 'help', 1: 'supervision', 2: 'take_over'}


@dataclass(frozen=True)
class PolicyAnswer:
    """An automatic answer and the note that explains it."""

    answer: str
    note: str


@dataclass(frozen=True)
class OperatorPolicy:
    """Answer operator requests from a table."""

    default: PolicyAnswer
    by_kind: Mapping[str, PolicyAnswer] = field(default_factory=dict)
    by_mitigation: Mapping[str, PolicyAnswer] = field(default_factory=dict)

    def answer(self, kind: int, mitigation: str) -> PolicyAnswer:
        """Return the answer to a request of `kind` prompted by `mitigation`."""
        if mitigation in self.by_mitigation:
            return self.by_mitigation[mitigation]
        return self.by_kind.get(KINDS.get(kind, ''), self.default)


def load_policy(path: str | Path) -> OperatorPolicy:
    """Read a policy file; errors name the file and the field."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text(encoding='utf-8'))
    except OSError as e:
        raise ValueError(f'{path}: cannot read the auto-answer policy: {e}') from e
    except yaml.YAMLError as e:
        raise ValueError(f'{path}: malformed YAML: {e}') from e
    if not isinstance(data, dict) or 'default' not in data:
        raise ValueError(f'{path}: a policy needs a "default" answer')
    default = _entry(data['default'], path, 'default')
    by_kind = {k: _entry(v, path, f'by_kind.{k}') for k, v in (data.get('by_kind') or {}).items()}
    unknown = set(by_kind) - set(KINDS.values())
    if unknown:
        raise ValueError(f'{path}: by_kind: unknown kind(s) {", ".join(sorted(unknown))} '
                         f'(known: {", ".join(KINDS.values())})')
    by_mitigation = {k: _entry(v, path, f'by_mitigation.{k}')
                     for k, v in (data.get('by_mitigation') or {}).items()}
    return OperatorPolicy(default, by_kind, by_mitigation)


def _entry(value, path: Path, where: str) -> PolicyAnswer:
    if not isinstance(value, dict) or value.get('answer') not in ANSWERS:
        raise ValueError(f'{path}: {where}.answer must be one of {", ".join(ANSWERS)}, '
                         f'got {value!r}')
    return PolicyAnswer(value['answer'], str(value.get('note', '')))
