"""Compile a model's states and actions to integer bitmasks for fast enumeration.

Every fact is one bit (set when true); every value of a group is one bit (exactly one bit
of a group is set).  A condition compiles to a pair of masks ``(pos, neg)``: a state ``s``
satisfies it when ``s & pos == pos`` and ``s & neg == 0``.  An action compiles to its
precondition masks and to ``keep``/``add`` masks, so applying it is ``(s & keep) | add``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

from hrrt.model import Action, Condition, Model, Value, format_literal

__all__ = ["CompiledAction", "StateSpace"]


@dataclass(frozen=True)
class CompiledAction:
    """An action as bitmasks: applicable when ``s & pos == pos and not s & neg``."""

    name: str
    index: int
    pos: int
    neg: int
    keep: int
    add: int

    def applicable(self, state: int) -> bool:
        """Return whether the action's precondition holds in ``state``."""
        return state & self.pos == self.pos and not state & self.neg

    def apply(self, state: int) -> int:
        """Return the successor of ``state`` (the precondition is not checked)."""
        return (state & self.keep) | self.add


class StateSpace:
    """The bit layout of a model's states, its compiled actions and unsafe conditions."""

    def __init__(self, model: Model) -> None:
        """Lay out one bit per fact and per group value, in model order."""
        self.model = model
        self.atoms: list[tuple[str, Value]] = []
        self.bit: dict[tuple[str, Value], int] = {}
        self.group_mask: dict[str, int] = {}
        for fact in model.facts:
            self.bit[(fact.name, True)] = len(self.atoms)
            self.atoms.append((fact.name, True))
        for group in model.groups:
            mask = 0
            for value in group.values:
                self.bit[(group.name, value)] = len(self.atoms)
                mask |= 1 << len(self.atoms)
                self.atoms.append((group.name, value))
            self.group_mask[group.name] = mask
        self.full = (1 << len(self.atoms)) - 1
        self.actions = tuple(self.compile_action(a, i) for i, a in enumerate(model.actions))
        self.unsafe = tuple(self.masks(u.when) for u in model.unsafe)

    @property
    def n_bits(self) -> int:
        """Return the number of bits of a state."""
        return len(self.atoms)

    def masks(self, condition: Condition) -> tuple[int, int]:
        """Return the ``(pos, neg)`` masks of a condition."""
        pos = neg = 0
        for var, value in condition:
            if value is False:
                neg |= 1 << self.bit[(var, True)]
            else:
                pos |= 1 << self.bit[(var, value)]
        return pos, neg

    def compile_action(self, action: Action, index: int) -> CompiledAction:
        """Return the bitmask form of ``action``."""
        pos, neg = self.masks(action.pre)
        add = delete = 0
        for var in action.add:
            add |= 1 << self.bit[(var, True)]
        for var in action.delete:
            delete |= 1 << self.bit[(var, True)]
        for var, value in action.sets:
            bit = 1 << self.bit[(var, value)]
            add |= bit
            delete |= self.group_mask[var] & ~bit
        return CompiledAction(action.name, index, pos, neg, self.full & ~delete, add)

    def encode(self, assignment: Mapping[str, Value]) -> int:
        """Return the state of a full assignment (every variable named)."""
        state = 0
        for var, value in assignment.items():
            if value is False:
                continue
            state |= 1 << self.bit[(var, value)]
        return state

    def initial_states(self) -> list[int]:
        """Return the model's initial states, in model order."""
        return [self.encode(self.model.initial_assignment(i)) for i in self.model.initial]

    def decode(self, state: int) -> dict[str, Value]:
        """Return the full assignment of ``state`` (variables in model order)."""
        out: dict[str, Value] = {}
        for i, (var, value) in enumerate(self.atoms):
            if value is True:
                out[var] = bool(state >> i & 1)
            elif state >> i & 1:
                out[var] = value
        return out

    def satisfies(self, state: int, masks: tuple[int, int]) -> bool:
        """Return whether ``state`` satisfies the condition compiled to ``masks``."""
        pos, neg = masks
        return state & pos == pos and not state & neg

    def unsafe_flags(self, state: int) -> int:
        """Return a bitmask of the unsafe conditions (model order) that ``state`` satisfies."""
        flags = 0
        for i, (pos, neg) in enumerate(self.unsafe):
            if state & pos == pos and not state & neg:
                flags |= 1 << i
        return flags

    def format_state(self, state: int) -> str:
        """Return ``state`` as its group values and true facts (false facts are omitted)."""
        parts = []
        for group in self.model.groups:
            for value in group.values:
                if state >> self.bit[(group.name, value)] & 1:
                    parts.append(f"{group.name}={value}")
        parts += [f.name for f in self.model.facts if state >> self.bit[(f.name, True)] & 1]
        return "{" + ", ".join(parts) + "}"

    def format_change(self, source: int, target: int) -> str:
        """Return the literals that differ from ``source`` to ``target``."""
        before, after = self.decode(source), self.decode(target)
        changed = [format_literal(var, after[var]) for var in after if after[var] != before[var]]
        return ", ".join(changed) if changed else "no change"
