"""Compile a model's states and actions to integer bitmasks for fast enumeration.

Every fact is one bit (set when true); every group is a field of ceil(log2(n)) bits that
holds the index of its value, so a state of f facts and groups of n_1..n_k values is an
integer of f + sum(ceil(log2 n_i)) bits.  A condition compiles to a pair of masks
``(pos, neg)``: a state ``s`` satisfies it when ``s & pos == pos`` and ``s & neg == 0``
(a group value fixes every bit of its field, the ones in ``pos`` and the zeros in
``neg``).  An action compiles to its precondition masks and ``keep``/``add`` masks, so
applying it is ``(s & keep) | add``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Iterable, Mapping

from hrrt.model import Action, Condition, Model, Value, format_literal

__all__ = ["ActionMasks", "CompiledAction", "Field", "StateSpace"]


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


@dataclass(frozen=True)
class Field:
    """The bits of a group: ``mask`` covers them, a value is its index shifted by ``shift``."""

    name: str
    shift: int
    mask: int
    values: tuple[str, ...]

    def code(self, value: str) -> int:
        """Return the bits of ``value`` in place."""
        return self.values.index(value) << self.shift

    def value(self, state: int) -> str:
        """Return the group's value in ``state``."""
        return self.values[(state & self.mask) >> self.shift]


#: An action as plain integers, the form the enumeration loops over:
#: ``(index, pos, neg, keep, add)`` (see :class:`CompiledAction`).
ActionMasks = tuple[int, int, int, int, int]


class StateSpace:
    """The bit layout of a model's states, its compiled actions and unsafe conditions.

    ``table`` holds every action as :data:`ActionMasks`, in model order, compiled once in
    the constructor, and ``anchor`` each action's most selective group (see
    :meth:`_compile_all`); ``actions`` holds the same masks as :class:`CompiledAction`
    objects, built on first use: the enumeration needs only the integers, and 10^5
    long-lived objects would cost it a few full collections of the cyclic garbage
    collector.
    """

    def __init__(self, model: Model) -> None:
        """Lay out one bit per fact, then one field per group, in model order."""
        self.model = model
        self.fact_bit: dict[str, int] = {}
        for i, fact in enumerate(model.facts):
            self.fact_bit[fact.name] = i
        shift = len(model.facts)
        self.fields: dict[str, Field] = {}
        self._group_codes: dict[str, dict[str, int]] = {}
        for group in model.groups:
            width = max(1, (len(group.values) - 1).bit_length())
            field = Field(group.name, shift, ((1 << width) - 1) << shift, group.values)
            self.fields[group.name] = field
            self._group_codes[group.name] = {value: j << shift
                                             for j, value in enumerate(group.values)}
            shift += width
        self.n_bits = shift
        self.full = (1 << shift) - 1
        self.table: tuple[ActionMasks, ...]
        self.anchor: tuple[int, ...]
        self.table, self.anchor = self._compile_all(model.actions)
        self.unsafe = tuple(self.masks(u.when) for u in model.unsafe)

    @cached_property
    def actions(self) -> tuple[CompiledAction, ...]:
        """Return every action as a :class:`CompiledAction`, in model order."""
        return tuple(CompiledAction(a.name, *masks)
                     for a, masks in zip(self.model.actions, self.table))

    def code(self, var: str, value: str) -> int:
        """Return the bits of group ``var`` holding ``value``, in place."""
        return self._group_codes[var][value]

    def masks(self, condition: Condition) -> tuple[int, int]:
        """Return the ``(pos, neg)`` masks of a condition."""
        pos = neg = 0
        for var, value in condition:
            if value is True:
                pos |= 1 << self.fact_bit[var]
            elif value is False:
                neg |= 1 << self.fact_bit[var]
            else:
                code = self._group_codes[var][value]
                pos |= code
                neg |= self.fields[var].mask & ~code
        return pos, neg

    def compile_action(self, action: Action, index: int) -> CompiledAction:
        """Return the bitmask form of ``action``."""
        return CompiledAction(action.name, *self._compile_all((action,), index)[0][0])

    def _compile_all(self, actions: Iterable[Action], start: int = 0
                     ) -> tuple[tuple[ActionMasks, ...], tuple[int, ...]]:
        """Return the masks of ``actions``, indexed from ``start``, and their anchors.

        The same computation as :meth:`masks` and the effects, in one loop with the
        per-variable look-ups bound once: this is most of the set-up time of a model with
        many actions.  An action's anchor is the index (in model order) of the group with
        the most values that its precondition names, the earlier group on a tie, or -1
        when it names none: the value it requires there selects the fewest states, and
        ``pos & fields[group].mask`` is that value's code.
        """
        fact = {name: 1 << bit for name, bit in self.fact_bit.items()}
        codes = self._group_codes
        field_mask = {name: f.mask for name, f in self.fields.items()}
        rank = {name: (len(f.values), -i) for i, (name, f) in enumerate(self.fields.items())}
        full = self.full
        out = []
        append = out.append
        anchors = []
        anchor_of = anchors.append
        for index, action in enumerate(actions, start):
            pos = neg = add = delete = 0
            anchor = None
            for var, value in action.pre:
                if value is True:
                    pos |= fact[var]
                elif value is False:
                    neg |= fact[var]
                else:
                    code = codes[var][value]
                    pos |= code
                    neg |= field_mask[var] & ~code
                    if anchor is None or rank[var] > rank[anchor]:
                        anchor = var
            for var in action.add:
                add |= fact[var]
            for var in action.delete:
                delete |= fact[var]
            for var, value in action.sets:
                delete |= field_mask[var]
                add |= codes[var][value]
            append((index, pos, neg, full & ~delete, add))
            anchor_of(-1 if anchor is None else -rank[anchor][1])
        return tuple(out), tuple(anchors)

    def encode(self, assignment: Mapping[str, Value]) -> int:
        """Return the state of an assignment (facts not named are false, groups index 0)."""
        state = 0
        for var, value in assignment.items():
            if value is True:
                state |= 1 << self.fact_bit[var]
            elif value is not False:
                state |= self._group_codes[var][value]
        return state

    def initial_states(self) -> list[int]:
        """Return the model's initial states, in model order."""
        return [self.encode(self.model.initial_assignment(i)) for i in self.model.initial]

    def decode(self, state: int) -> dict[str, Value]:
        """Return the full assignment of ``state`` (variables in model order)."""
        out: dict[str, Value] = {name: bool(state >> bit & 1)
                                 for name, bit in self.fact_bit.items()}
        for name, field in self.fields.items():
            out[name] = field.value(state)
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

    def values_seen(self, states: Iterable[int]) -> dict[str, frozenset[str]]:
        """Return, for every group, the values it takes in some state of ``states``."""
        pool = states if isinstance(states, (list, tuple, set, frozenset)) else list(states)
        out = {}
        for name, field in self.fields.items():
            mask, shift = field.mask, field.shift
            out[name] = frozenset(field.values[c] for c in {(s & mask) >> shift for s in pool})
        return out

    def format_state(self, state: int) -> str:
        """Return ``state`` as its group values and true facts (false facts are omitted)."""
        parts = [f"{name}={field.value(state)}" for name, field in self.fields.items()]
        parts += [name for name, bit in self.fact_bit.items() if state >> bit & 1]
        return "{" + ", ".join(parts) + "}"

    def format_change(self, source: int, target: int) -> str:
        """Return the literals that differ from ``source`` to ``target``."""
        before, after = self.decode(source), self.decode(target)
        changed = [format_literal(var, after[var]) for var in after if after[var] != before[var]]
        return ", ".join(changed) if changed else "no change"
