"""Extend an environment's hazard knowledge with what red-teaming found, once a person approves.

Two kinds of finding come in:

* a red-teamed hypothesis M^i (see `hrrt.model`): hazards that the environment's hazard table
  lacks, added by HRRT4 edits, and known hazards whose likelihood, consequence, consequence
  states or mitigation the red team changed (a new condition on a known hazard);
* the proposals of `hrrt falsify --propose` (format ``hrrt-knowledge-proposals/1``): each
  region of violations as a proposed hazard, with the fix it was routed to. Only a finding
  routed to the knowledge can be fixed here; one routed to the detector or the executor is a
  blind spot or a fault that retraining the RMAUM cannot fix, and is reported, never added.

`changes_from_hypothesis` and `changes_from_proposals` list the candidate changes, each with
its provenance and what it changes; nothing is applied until `apply_changes` gets the approved
ones and the approver's name, which every changed hazard's ``source`` then records. The RMAUM
is retrained on the extended knowledge afterwards.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Mapping, Sequence

from hrrt.knowledge import EnvironmentKnowledge, Hazard, MitigatingAction, knowledge_from_dict
from hrrt.model import Model

#: the format of `hrrt falsify --propose`'s proposals.json
PROPOSALS_FORMAT = 'hrrt-knowledge-proposals/1'
ADD, UPDATE = 'add', 'update'
#: where a falsification finding is fixed (falsify_report.route names these)
ROUTE_KNOWLEDGE = 'knowledge'


@dataclass(frozen=True)
class Change:
    """One candidate change to the knowledge: a new hazard or an update of a known one."""

    kind: str  # ADD or UPDATE
    hazard: Hazard  # the hazard as it would be written (its source without the approval)
    differences: tuple[str, ...] = ()  # UPDATE: 'likelihood 2 -> 4', ...
    action: MitigatingAction | None = None  # a mitigating action the knowledge lacks

    @property
    def name(self) -> str:
        return self.hazard.name

    def summary(self) -> str:
        """Return the change in one line."""
        h = self.hazard
        if self.kind == ADD:
            what = (f'add {h.name}: L{h.likelihood} C{h.consequence}, mitigation '
                    f'{h.mitigation}')
            return what + (f' (a new action, autonomy {self.action.autonomy:g})'
                           if self.action else '')
        return f'update {h.name}: {"; ".join(self.differences)}'


@dataclass(frozen=True)
class Refused:
    """A finding that the knowledge cannot fix, with the fix it needs instead."""

    name: str
    route: str  # detector, executor, unknown, or known (the knowledge holds it already)
    why: str

    def describe(self) -> str:
        """Return why the finding is not added, in words."""
        if self.route == 'known':
            return self.why
        if self.route == 'unknown':
            return 'not routed' + (f': {self.why}' if self.why else '')
        return f'routed to the {self.route}' + (f': {self.why}' if self.why else '')


def _provenance(hypothesis: Model, name: str, kinds: Sequence[str]) -> str:
    entry = next((h for h in reversed(hypothesis.history)
                  if h.kind in kinds and h.target == name), None)
    if entry is None:
        return 'no edit history'
    return (f'iteration {entry.iteration}, question {entry.question!r}, answered by '
            f'{entry.member}, approved by {entry.approved_by}')


def changes_from_hypothesis(knowledge: EnvironmentKnowledge, hypothesis: Model,
                            origin: str | Path) -> list[Change]:
    """Return the hypothesis's hazards that the knowledge lacks, and its known hazards that it
    changed, as candidate changes.

    Raises ValueError naming the hazard when a new hazard has no mitigation, or a mitigation
    that neither the knowledge nor the hypothesis defines.
    """
    known = {h.name: h for h in knowledge.hazards}
    actions = {a.name for a in knowledge.actions}
    hypothesis_actions = {m.name: m for m in hypothesis.mitigations}
    changes = []
    for hazard in hypothesis.hazards:
        before = known.get(hazard.name)
        mitigation = hazard.mitigation or (before.mitigation if before else None)
        if not mitigation:
            raise ValueError(f'{origin}: hazard {hazard.name!r} has no mitigation, so the RMAUM '
                             'cannot learn what resolves it')
        action = None
        if mitigation not in actions:
            if mitigation not in hypothesis_actions:
                raise ValueError(f'{origin}: hazard {hazard.name!r} names an unknown mitigation '
                                 f'{mitigation!r}')
            action = MitigatingAction(mitigation, float(hypothesis_actions[mitigation].autonomy))
        if before is None:
            why = _provenance(hypothesis, hazard.name, ('add_hazard',))
            changes.append(Change(ADD, Hazard(
                name=hazard.name, likelihood=hazard.likelihood, consequence=hazard.consequence,
                consequence_states=tuple(hazard.consequence_states),
                label=hazard.label or hazard.name.replace('_', ' ').capitalize(),
                mitigation=mitigation, source=f'red-teamed (HRRT4) in {origin}: {why}'),
                action=action))
            continue
        after = replace(before, likelihood=hazard.likelihood, consequence=hazard.consequence,
                        consequence_states=tuple(hazard.consequence_states),
                        mitigation=mitigation)
        differences = tuple(
            f'{field} {getattr(before, field)!r} -> {getattr(after, field)!r}'
            if field == 'consequence_states' else
            f'{field} {getattr(before, field)} -> {getattr(after, field)}'
            for field in ('likelihood', 'consequence', 'consequence_states', 'mitigation')
            if getattr(before, field) != getattr(after, field))
        if differences:
            why = _provenance(hypothesis, hazard.name, ('add_hazard',))
            source = f'changed by red-teaming (HRRT4) in {origin}: {why}'
            changes.append(Change(UPDATE, replace(after, source='; '.join(
                s for s in (before.source, source) if s)), differences, action))
    return changes


def changes_from_proposals(knowledge: EnvironmentKnowledge, proposals: Mapping[str, Any],
                           origin: str | Path) -> tuple[list[Change], list[Refused]]:
    """Return the falsification proposals routed to the knowledge as candidate changes, and
    the others with the fix they need.

    Raises ValueError naming the file when `proposals` is not a proposals document of the
    knowledge's environment, or a proposal is malformed.
    """
    if not isinstance(proposals, Mapping) or proposals.get('format') != PROPOSALS_FORMAT:
        raise ValueError(f'{origin}: not a proposals file of hrrt falsify --propose (format '
                         f'{PROPOSALS_FORMAT!r})')
    if proposals.get('environment') != knowledge.environment:
        raise ValueError(f'{origin}: proposals for {proposals.get("environment")!r}, not for '
                         f'the {knowledge.environment!r} knowledge')
    known = set(knowledge.hazard_names)
    changes, refused = [], []
    entries = proposals.get('proposals')
    if not isinstance(entries, list):
        raise ValueError(f'{origin}: proposals must be a list')
    for i, entry in enumerate(entries):
        if not isinstance(entry, Mapping) or not isinstance(entry.get('hazard'), Mapping):
            raise ValueError(f'{origin}: proposals[{i}] has no hazard mapping')
        data = dict(entry['hazard'])
        name = str(data.get('name', f'proposals[{i}]'))
        route = entry.get('route')
        if not isinstance(route, Mapping) or not route.get('fix'):
            # an unrouted finding may be a blind spot: the knowledge is not where it goes
            refused.append(Refused(name, 'unknown', 'the proposal carries no route'))
            continue
        if route['fix'] != ROUTE_KNOWLEDGE:
            refused.append(Refused(name, str(route['fix']), str(route.get('why', ''))))
            continue
        if name in known:
            refused.append(Refused(name, 'known', 'the knowledge already holds this hazard'))
            continue
        # validate the one hazard in the knowledge's own schema (names the field at fault)
        try:
            checked = knowledge_from_dict({**knowledge.to_dict(), 'hazards': [
                *knowledge.to_dict()['hazards'], data]}, origin=f'{origin} proposals[{i}]')
        except ValueError as e:
            raise ValueError(str(e)) from None
        changes.append(Change(ADD, checked.hazard(name)))
    return changes, refused


def apply_changes(knowledge: EnvironmentKnowledge, changes: Sequence[Change],
                  approved_by: str) -> EnvironmentKnowledge:
    """Return the knowledge with the approved `changes` applied, each hazard's source naming
    `approved_by`."""
    if not approved_by.strip():
        raise ValueError('an approved change needs the approver\'s name')
    hazards = list(knowledge.hazards)
    actions = {a.name: a for a in knowledge.actions}
    index = {h.name: i for i, h in enumerate(hazards)}
    for change in changes:
        hazard = replace(change.hazard, source=f'{change.hazard.source}; approved for the '
                         f'knowledge by {approved_by}')
        if change.action is not None:
            actions.setdefault(change.action.name, change.action)
        if change.kind == UPDATE:
            hazards[index[change.name]] = hazard
        else:
            index[change.name] = len(hazards)
            hazards.append(hazard)
    data = replace(knowledge, hazards=tuple(hazards)).to_dict()
    data['actions'] = [{'name': a.name, 'autonomy': a.autonomy} for a in actions.values()]
    return knowledge_from_dict(data, origin=f'{knowledge.environment} knowledge, extended')


def extend_knowledge(knowledge: EnvironmentKnowledge, hypothesis: Model,
                     origin: str | Path, approved_by: str = 'policy:approve-all'
                     ) -> tuple[EnvironmentKnowledge, list[str]]:
    """Return the knowledge with every new hazard of the hypothesis added, and their names.

    Known hazards stay as they are (`changes_from_hypothesis` lists their changes for review).
    """
    added = [c for c in changes_from_hypothesis(knowledge, hypothesis, origin) if c.kind == ADD]
    return apply_changes(knowledge, added, approved_by), [c.name for c in added]
