"""Extend an environment's hazard knowledge with what red-teaming found.

A red-teamed hypothesis M^i (see `hrrt.model`) may hold hazards that the environment's hazard
table lacks, added by HRRT4 edits. `extend_knowledge` adds each of them to the knowledge,
with the mitigation the blue team gave it, the mitigating action itself when it is new, and a
`source` line that names the hypothesis file and the edit's provenance (iteration, question,
who answered and who approved). The RMAUM is then retrained on the extended knowledge.
"""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from hrrt.knowledge import EnvironmentKnowledge, Hazard, MitigatingAction, knowledge_from_dict
from hrrt.model import Model


def extend_knowledge(knowledge: EnvironmentKnowledge, hypothesis: Model,
                     origin: str | Path) -> tuple[EnvironmentKnowledge, list[str]]:
    """Return the knowledge extended with the hypothesis's new hazards, and their names.

    Raises ValueError naming the hazard when a new hazard has no mitigation, or a mitigation
    that neither the knowledge nor the hypothesis defines.
    """
    known = set(knowledge.hazard_names)
    actions = {a.name: a for a in knowledge.actions}
    hypothesis_actions = {m.name: m for m in hypothesis.mitigations}
    hazards = list(knowledge.hazards)
    added = []
    for hazard in hypothesis.hazards:
        if hazard.name in known:
            continue
        if not hazard.mitigation:
            raise ValueError(f'{origin}: hazard {hazard.name!r} has no mitigation, so the RMAUM '
                             'cannot learn what resolves it')
        if hazard.mitigation not in actions:
            if hazard.mitigation not in hypothesis_actions:
                raise ValueError(f'{origin}: hazard {hazard.name!r} names an unknown mitigation '
                                 f'{hazard.mitigation!r}')
            m = hypothesis_actions[hazard.mitigation]
            actions[m.name] = MitigatingAction(m.name, float(m.autonomy))
        provenance = next((h for h in hypothesis.history
                           if h.kind == 'add_hazard' and h.target == hazard.name), None)
        why = (f'iteration {provenance.iteration}, question {provenance.question!r}, answered '
               f'by {provenance.member}, approved by {provenance.approved_by}'
               if provenance else 'no edit history')
        hazards.append(Hazard(
            name=hazard.name, likelihood=hazard.likelihood, consequence=hazard.consequence,
            consequence_states=tuple(hazard.consequence_states),
            label=hazard.label or hazard.name.replace('_', ' ').capitalize(),
            mitigation=hazard.mitigation,
            source=f'red-teamed (HRRT4) in {origin}: {why}'))
        added.append(hazard.name)
    extended = replace(knowledge, hazards=tuple(hazards))
    data = extended.to_dict()
    data['actions'] = [{'name': a.name, 'autonomy': a.autonomy} for a in actions.values()]
    return knowledge_from_dict(data, origin=str(origin)), added
