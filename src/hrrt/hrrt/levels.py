"""Run HRRT levels 2 and 3 on a model: possibilities, assumptions and their findings.

* :func:`hrrt2` enumerates the possibilities (s, a, s') the model allows over the states
  reachable from its initial states (breadth-first, bounded), and each action as a
  partial-state transition (pre, a, post; :func:`partial_transitions`, computed when the
  result's ``partial`` is first used).  It flags possibilities that enter an unsafe
  state, actions that never apply, actions whose own post-state is unsafe and unsafe
  initial states, and reports the counts.
* :func:`hrrt3` lists the assumptions of every action, w_pre = ({s}, a) and
  w_post = (a, {s}), and flags preconditions that no reachable state satisfies,
  postconditions that nothing uses, and changes of safety-relevant states that no
  precondition or validation action checks first.

Both return frozen results; :func:`findings` turns them into the :class:`Finding` list that
prompts the questions of level 4, and :func:`hrrt2_report` / :func:`hrrt3_report` render
them as Markdown.  Everything is deterministic: model order, then breadth-first order.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Mapping, Sequence

from hrrt.model import Action, Condition, Model, Value, format_condition, format_literal
from hrrt.statespace import ActionMasks, StateSpace

__all__ = [
    "DEFAULT_BOUND",
    "FINDING_KINDS",
    "Finding",
    "Hrrt2Result",
    "Hrrt3Result",
    "PartialTransition",
    "Possibility",
    "UnsafeEntry",
    "findings",
    "hrrt2",
    "hrrt2_report",
    "hrrt3",
    "hrrt3_report",
    "partial_transitions",
]

#: Default bound of HRRT2: the most states it explores.
DEFAULT_BOUND = 100_000

#: The kinds of findings, in report order, with the level that produces them.
FINDING_KINDS: dict[str, int] = {
    "unsafe_initial_state": 2,
    "enters_unsafe": 2,
    "must_enter_unsafe": 2,
    "never_applies": 2,
    "unsatisfied_precondition": 3,
    "unused_postcondition": 3,
    "unchecked_safety_change": 3,
}


@dataclass(frozen=True)
class Possibility:
    """One possibility (s, a, s'): states as bitmasks of the model's :class:`StateSpace`."""

    source: int
    action: str
    target: int


@dataclass(frozen=True)
class UnsafeEntry:
    """The possibilities by one action that enter one unsafe condition."""

    unsafe: str
    action: str
    count: int
    example: Possibility


@dataclass(frozen=True)
class PartialTransition:
    """An action as a partial-state transition (pre, a, post) and the unsafe states it meets.

    ``must_enter``: unsafe conditions the post-state satisfies (and the pre-state does not);
    ``may_enter``: unsafe conditions the action moves toward and the post-state allows.
    """

    action: str
    pre: Condition
    effects: Condition
    must_enter: tuple[str, ...]
    may_enter: tuple[str, ...]

    @property
    def post(self) -> Condition:
        """Return the post-state: the precondition overridden by the effects."""
        post = dict(self.pre)
        post.update(self.effects)
        return tuple(post.items())


@dataclass(frozen=True)
class Hrrt2Result:
    """The possibilities of a model: counts, flagged possibilities and partial transitions."""

    model: str
    bound: int
    n_initial: int
    n_states: int
    n_unsafe_states: int
    n_possibilities: int
    truncated: bool
    per_action: tuple[tuple[str, int], ...]
    entering: tuple[UnsafeEntry, ...]
    never_applies: tuple[str, ...]
    unsafe_initial: tuple[tuple[str, str], ...]
    ever_true: int
    always_true: int
    space: StateSpace = field(repr=False, compare=False)
    states: tuple[int, ...] = field(default=(), repr=False, compare=False)
    source: Model | None = field(default=None, repr=False, compare=False)

    @cached_property
    def partial(self) -> tuple[PartialTransition, ...]:
        """Return every action as a partial-state transition (computed on first use)."""
        if self.source is None:
            return ()
        return partial_transitions(self.source)

    def values_seen(self) -> dict[str, frozenset[str]]:
        """Return, for every group, the values it takes in some explored state."""
        return self.space.values_seen(self.states)

    @property
    def n_entering(self) -> int:
        """Return the number of possibilities that enter an unsafe state."""
        return sum(e.count for e in self.entering)

    def count(self, action: str) -> int:
        """Return the number of possibilities of ``action``."""
        return dict(self.per_action)[action]


@dataclass(frozen=True)
class Finding:
    """One thing HRRT2 or HRRT3 found, with the fields that fill a question's template."""

    level: int
    kind: str
    subject: str
    summary: str
    fields: Mapping[str, Any] = field(default_factory=dict)
    context: tuple[str, ...] = ()

    @property
    def id(self) -> str:
        """Return the finding's stable identifier ``kind:subject``."""
        return f"{self.kind}:{self.subject}"


@dataclass(frozen=True)
class Hrrt3Result:
    """The assumptions of every action and the flagged ones."""

    model: str
    assumptions: tuple[tuple[str, Condition, Condition], ...]
    flags: tuple[Finding, ...]

    def flagged(self, kind: str) -> tuple[Finding, ...]:
        """Return the flags of one kind."""
        return tuple(f for f in self.flags if f.kind == kind)


# -- HRRT2 ----------------------------------------------------------------------------------
def hrrt2(model: Model, bound: int = DEFAULT_BOUND, space: StateSpace | None = None) -> Hrrt2Result:
    """Enumerate the possibilities (s, a, s') of ``model`` from its initial states.

    Explore at most ``bound`` states breadth-first (actions in model order); possibilities
    of explored states that lead beyond the bound are counted but their targets are not
    explored, and the result says ``truncated``.  A possibility *enters* an unsafe state
    when s' satisfies an unsafe condition that s does not.
    """
    if isinstance(bound, bool) or not isinstance(bound, int) or bound < 1:
        raise ValueError(f"hrrt2(): bound must be a positive integer, got {bound!r}")
    space = space or StateSpace(model)
    free, anchored = _index_actions(space)
    # the unsafe conditions as (flag bit, pos, neg), tested inline: a method call per new
    # state is a large share of its visit when a state has a single applicable action
    unsafe = [(1 << i, pos, neg) for i, (pos, neg) in enumerate(space.unsafe)]
    flags_of = space.unsafe_flags
    visited: dict[int, int] = {}
    queue: list[int] = []
    unsafe_initial: list[tuple[str, str]] = []
    for init, state in zip(model.initial, space.initial_states()):
        flags = flags_of(state)
        for i, u in enumerate(model.unsafe):
            if flags >> i & 1:
                unsafe_initial.append((init.name, u.name))
        if state not in visited and len(visited) < bound:
            visited[state] = flags
            queue.append(state)
    counts = [0] * len(space.table)
    entering: dict[tuple[int, int], list[Any]] = {}
    truncated = False
    ever, always = 0, space.full
    visited_get, enqueue = visited.get, queue.append
    # every action filed under one group (a ladder): a state's candidates are one look-up
    only = anchored[0] if len(anchored) == 1 and not free else None
    only_mask, only_table = only if only is not None else (0, {})
    n_visited = len(visited)
    head = 0
    while head < len(queue):
        s = queue[head]
        head += 1
        us = visited[s]
        ever |= s
        always &= s
        if only is not None:
            candidates = only_table.get(s & only_mask, ())
        else:
            candidates = free
            if anchored:
                merged = False
                for gmask, table in anchored:
                    extra = table.get(s & gmask)
                    if extra:
                        candidates = candidates + extra if candidates else extra
                        merged = merged or candidates is not extra
                if merged:
                    candidates = sorted(candidates)
        for idx, pos, neg, keep, add in candidates:
            if s & pos != pos or s & neg:
                continue
            t = (s & keep) | add
            counts[idx] += 1
            ut = visited_get(t)
            if ut is None:
                ut = 0
                for bit, upos, uneg in unsafe:
                    if t & upos == upos and not t & uneg:
                        ut |= bit
                if n_visited < bound:
                    visited[t] = ut
                    enqueue(t)
                    n_visited += 1
                else:
                    truncated = True
            new = ut & ~us
            if new:
                bit = 0
                while new:
                    if new & 1:
                        entry = entering.get((idx, bit))
                        if entry is None:
                            entering[(idx, bit)] = [1, s, t]
                        else:
                            entry[0] += 1
                    new >>= 1
                    bit += 1
    names = [a.name for a in model.actions]
    entries = tuple(
        UnsafeEntry(model.unsafe[u].name, names[a], c, Possibility(s, names[a], t))
        for (a, u), (c, s, t) in sorted(entering.items(), key=lambda kv: (kv[0][1], kv[0][0]))
    )
    return Hrrt2Result(
        model=model.name, bound=bound, n_initial=len(model.initial), n_states=len(visited),
        n_unsafe_states=len(visited) - list(visited.values()).count(0),
        n_possibilities=sum(counts), truncated=truncated,
        per_action=tuple(zip(names, counts)), entering=entries,
        never_applies=tuple(n for n, c in zip(names, counts) if c == 0),
        unsafe_initial=tuple(unsafe_initial),
        ever_true=ever, always_true=always, space=space, states=tuple(queue), source=model,
    )


def _index_actions(space: StateSpace
                   ) -> tuple[tuple[ActionMasks, ...],
                              list[tuple[int, dict[int, tuple[ActionMasks, ...]]]]]:
    """Index the actions by a group value they require, so a state skips most of them.

    An action whose precondition names a group is filed under the value it requires of
    its anchor, its largest such group (the most selective, see ``StateSpace.anchor``);
    the others are checked in every state.  Within a state the candidates are checked in
    model order.  The index holds tuples, not lists: a tuple of untracked tuples leaves
    the cyclic garbage collector's view, and 10^5 long-lived lists would cost a few full
    collections of the model's heap.
    """
    masks = [f.mask for f in space.fields.values()]
    free: list[ActionMasks] = []
    tables: list[dict[int, Any]] = [{} for _ in masks]
    shared: list[tuple[dict[int, Any], int]] = []  # values filed more than once
    for act, g in zip(space.table, space.anchor):
        if g < 0:
            free.append(act)
            continue
        table = tables[g]
        key = act[1] & masks[g]
        filed = table.get(key)
        if filed is None:
            table[key] = (act,)
        elif filed.__class__ is tuple:
            table[key] = [*filed, act]
            shared.append((table, key))
        else:
            filed.append(act)
    for table, key in shared:
        table[key] = tuple(table[key])
    anchored = [(mask, table) for mask, table in zip(masks, tables) if table]
    return tuple(free), anchored


def partial_transitions(model: Model) -> tuple[PartialTransition, ...]:
    """Return every action of ``model`` as a partial-state transition (pre, a, post).

    ``must_enter`` lists the unsafe conditions the post-state satisfies and the pre-state
    does not; ``may_enter`` those that the action moves toward (an effect sets one of
    their literals) and that the post-state leaves possible.
    """
    unsafe = [(u.name, dict(u.when)) for u in model.unsafe]
    by_var: dict[str, list[int]] = {}
    for i, (_, when) in enumerate(unsafe):
        for var in when:
            by_var.setdefault(var, []).append(i)
    out = []
    for a in model.actions:
        effects = a.effects
        touched = sorted({i for var, _ in effects for i in by_var.get(var, ())})
        if not touched:
            out.append(PartialTransition(a.name, a.pre, effects, (), ()))
            continue
        pre = dict(a.pre)
        post = dict(pre)
        post.update(effects)
        must, may = [], []
        for i in touched:
            name, when = unsafe[i]
            satisfied = compatible = True
            for v, val in when.items():
                got = post.get(v)
                if got != val:
                    satisfied = False
                    if got is not None:
                        compatible = False
                        break
            if satisfied:
                if any(pre.get(v) != val for v, val in when.items()):
                    must.append(name)
            elif compatible and any(when.get(v) == val and pre.get(v) != val
                                    for v, val in effects):
                may.append(name)
        out.append(PartialTransition(a.name, a.pre, effects, tuple(must), tuple(may)))
    return tuple(out)


# -- HRRT3 ----------------------------------------------------------------------------------
def hrrt3(model: Model, level2: Hrrt2Result | None = None) -> Hrrt3Result:
    """List the assumptions of every action of ``model`` and flag the doubtful ones.

    ``level2`` (the HRRT2 result of the same model, computed when None) gives the
    reachable states that preconditions are checked against.
    """
    level2 = level2 or hrrt2(model)
    space = level2.space
    assumptions = tuple((a.name, a.pre, a.effects) for a in model.actions)
    flags: list[Finding] = []
    flags += _unsatisfied(model, level2, space)
    flags += _unused(model)
    flags += _unchecked(model)
    return Hrrt3Result(model.name, assumptions, tuple(flags))


def _key(var: str, value: Value) -> str:
    """Return a literal as ``var=value`` (``true``/``false`` for facts), for finding ids."""
    text = str(value).lower() if isinstance(value, bool) else str(value)
    return f"{var}={text}"


def _unsatisfied(model: Model, level2: Hrrt2Result, space: StateSpace) -> list[Finding]:
    out = []
    scope = "within the bound" if level2.truncated else "reachable"
    seen = level2.values_seen()

    def holds_somewhere(var: str, value: Value) -> bool:
        if value is True:
            return bool(level2.ever_true >> space.fact_bit[var] & 1)
        if value is False:
            return not level2.always_true >> space.fact_bit[var] & 1
        return value in seen[var]

    for a in model.actions:
        missing = [(v, val) for v, val in a.pre if not holds_somewhere(v, val)]
        for var, value in missing:
            literal = format_literal(var, value)
            out.append(Finding(
                3, "unsatisfied_precondition", f"{a.name}:{_key(var, value)}",
                f"precondition {literal} of {a.name} holds in no {scope} state",
                {"action": a.name, "agent": a.agent, "literal": literal, "var": var,
                 "value": value, "pre": format_condition(a.pre)},
                (f"w_pre = ({{{format_condition(a.pre)}}}, {a.name})",),
            ))
        if not missing and a.pre and level2.count(a.name) == 0:
            out.append(Finding(
                3, "unsatisfied_precondition", f"{a.name}:jointly",
                f"every precondition literal of {a.name} holds in some {scope} state, but "
                f"no {scope} state satisfies them together",
                {"action": a.name, "agent": a.agent, "literal": format_condition(a.pre),
                 "var": "", "value": "", "pre": format_condition(a.pre)},
                (f"w_pre = ({{{format_condition(a.pre)}}}, {a.name})",),
            ))
    return out


def _uses(model: Model) -> tuple[set[tuple[str, Value]], set[str]]:
    literals: set[tuple[str, Value]] = set()
    for a in model.actions:
        literals.update(a.pre)
    literals.update(model.goal)
    for u in model.unsafe:
        literals.update(u.when)
    for h in model.hazards:
        literals.update(h.condition)
    variables = {var for var, _ in literals}
    for a in model.actions:
        variables.update(a.checks)
    for h in model.hazards:
        variables.update(h.consequence_states)
    return literals, variables


def _unused(model: Model) -> list[Finding]:
    literals, variables = _uses(model)
    checked = {var for a in model.actions for var in a.checks}
    consequences = {var for h in model.hazards for var in h.consequence_states}
    out = []
    for a in model.actions:
        for var, value in a.effects:
            if value is True:
                used = (var, True) in literals or var in consequences or var in checked
            elif value is False:
                used = var in variables  # deleting a fact matters to whatever reads it
            else:
                used = (var, value) in literals or var in checked
            if used:
                continue
            literal = format_literal(var, value)
            out.append(Finding(
                3, "unused_postcondition", f"{a.name}:{_key(var, value)}",
                f"postcondition {literal} of {a.name} is used by no precondition, goal, "
                f"unsafe condition, hazard or check",
                {"action": a.name, "agent": a.agent, "literal": literal, "var": var,
                 "value": value},
                (f"w_post = ({a.name}, {{{format_condition(a.effects)}}})",),
            ))
    return out


def _validated(model: Model, action: Action, variables: set[str]) -> list[str]:
    """Return the validation actions that check one of ``variables`` before ``action``."""
    pre = set(action.pre)
    return [v.name for v in model.validation_actions()
            if v.name != action.name and variables & set(v.checks) and pre & set(v.effects)]


def _unchecked(model: Model) -> list[Finding]:
    out = []
    for a in model.actions:
        pre = dict(a.pre)
        for var, value in a.effects:
            if pre.get(var) == value:
                continue  # not a change
            literal = format_literal(var, value)
            for u in model.unsafe:
                when = dict(u.when)
                if when.get(var) != value:
                    continue
                others = [(y, val) for y, val in u.when if y != var]
                excluded = any(y in pre and pre[y] != val for y, val in others)
                if excluded or _validated(model, a, set(when)):
                    continue
                fields: dict[str, Any] = {
                    "action": a.name, "agent": a.agent, "var": var, "value": value,
                    "literal": literal, "unsafe": u.name, "category": u.category,
                    "unsafe_when": format_condition(u.when),
                    "others": format_condition(tuple(others)) if others else "",
                }
                check = next(((y, val) for y, val in others if isinstance(val, bool)), None)
                if check is not None:
                    fields["check_var"], fields["check_value"] = check[0], not check[1]
                what = (f"without checking {format_condition(tuple(others))} first"
                        if others else "and no check precedes it")
                fields["what"] = what
                out.append(Finding(
                    3, "unchecked_safety_change", f"{a.name}:{_key(var, value)}:{u.name}",
                    f"{a.name} ({a.agent}) makes {literal}, part of unsafe condition "
                    f"{u.name} ({format_condition(u.when)}), {what}",
                    fields,
                    (f"w_pre = ({{{format_condition(a.pre)}}}, {a.name})",
                     f"w_post = ({a.name}, {{{format_condition(a.effects)}}})"),
                ))
            if value is not True:
                continue
            for h in model.hazards:
                if var not in h.consequence_states:
                    continue
                if var in pre or _validated(model, a, {var}):
                    continue
                out.append(Finding(
                    3, "unchecked_safety_change", f"{a.name}:{_key(var, value)}:{h.name}",
                    f"{a.name} ({a.agent}) makes {literal}, a consequence state of hazard "
                    f"{h.name} (L{h.likelihood} C{h.consequence}), and no check precedes it",
                    {"action": a.name, "agent": a.agent, "var": var, "value": value,
                     "literal": literal, "unsafe": h.name, "category": "hazard",
                     "unsafe_when": literal, "others": "", "what": "and no check precedes it"},
                    (f"w_pre = ({{{format_condition(a.pre)}}}, {a.name})",),
                ))
    return out


# -- findings -------------------------------------------------------------------------------
def findings(model: Model, level2: Hrrt2Result, level3: Hrrt3Result) -> list[Finding]:
    """Return the findings of HRRT2 and HRRT3 in report order (the prompts of HRRT4)."""
    space = level2.space
    out: list[Finding] = []
    for init, unsafe in level2.unsafe_initial:
        out.append(Finding(2, "unsafe_initial_state", f"{init}:{unsafe}",
                           f"initial state {init} is already unsafe ({unsafe})",
                           {"initial": init, "unsafe": unsafe}))
    for u in model.unsafe:
        entries = [e for e in level2.entering if e.unsafe == u.name]
        if not entries:
            continue
        total = sum(e.count for e in entries)
        first = entries[0].example
        example = (f"{space.format_state(first.source)} --{first.action}--> "
                   f"{space.format_state(first.target)}")
        out.append(Finding(
            2, "enters_unsafe", u.name,
            f"{total} possibilit{'y' if total == 1 else 'ies'} enter unsafe condition "
            f"{u.name} ({format_condition(u.when)}) by "
            f"{', '.join(e.action for e in entries)}",
            {"unsafe": u.name, "category": u.category, "unsafe_when": format_condition(u.when),
             "actions": ", ".join(e.action for e in entries), "count": total,
             "example": example, "action": entries[0].action},
            tuple(f"{e.action}: {e.count} possibilit{'y' if e.count == 1 else 'ies'}, e.g. "
                  f"{space.format_state(e.example.source)} -> "
                  f"{space.format_change(e.example.source, e.example.target)}"
                  for e in entries),
        ))
    for p in level2.partial:
        for unsafe in p.must_enter:
            out.append(Finding(
                2, "must_enter_unsafe", f"{p.action}:{unsafe}",
                f"{p.action} always ends in unsafe condition {unsafe}: its post-state "
                f"{{{format_condition(p.post)}}} satisfies it",
                {"action": p.action, "unsafe": unsafe, "post": format_condition(p.post)}))
    scope = " within the bound" if level2.truncated else ""
    for name in level2.never_applies:
        a = model.action(name)
        pre = format_condition(a.pre) if a else ""
        out.append(Finding(
            2, "never_applies", name,
            f"{name} never applies{scope}: no reachable state satisfies {{{pre}}}",
            {"action": name, "agent": a.agent if a else "", "pre": pre}))
    out += list(level3.flags)
    order = list(FINDING_KINDS)
    return sorted(out, key=lambda f: order.index(f.kind))


# -- reports --------------------------------------------------------------------------------
def _plural(n: int, one: str, many: str) -> str:
    return f"{n} {one if n == 1 else many}"


def _cell(text: str) -> str:
    return text.replace("|", "\\|")


def hrrt2_report(model: Model, level2: Hrrt2Result, title: str | None = None) -> str:
    """Return the HRRT2 analysis of ``model`` as Markdown."""
    space = level2.space
    head = title or model.name
    lines = [
        f"# HRRT2: possibilities of {head}",
        "",
        f"Breadth-first enumeration of the possibilities (s, a, s') from "
        f"{_plural(level2.n_initial, 'initial state', 'initial states')} "
        f"({', '.join(i.name for i in model.initial)}), bound {level2.bound} states.",
        "",
        "| measure | count |",
        "|---|---:|",
        f"| state bits (a bit per fact, a field per group) | {space.n_bits} |",
        f"| actions | {len(model.actions)} |",
        f"| reachable states | {level2.n_states} |",
        f"| reachable unsafe states | {level2.n_unsafe_states} |",
        f"| possibilities (s, a, s') | {level2.n_possibilities} |",
        f"| possibilities entering an unsafe state | {level2.n_entering} |",
        f"| actions that never apply | {len(level2.never_applies)} |",
        f"| bound reached | {'yes' if level2.truncated else 'no'} |",
        "",
        "## Possibilities per action",
        "",
        "| action | agent | kind | possibilities | entering unsafe |",
        "|---|---|---|---:|---:|",
    ]
    for a in model.actions:
        n_in = sum(e.count for e in level2.entering if e.action == a.name)
        lines.append(f"| {a.name} | {a.agent} | {a.kind} | {level2.count(a.name)} | {n_in} |")
    lines += ["", "## Possibilities entering unsafe states", ""]
    if level2.unsafe_initial:
        for init, unsafe in level2.unsafe_initial:
            lines.append(f"- initial state {init} is already unsafe: {unsafe}")
        lines.append("")
    if not level2.entering:
        lines.append("None.")
    for u in model.unsafe:
        entries = [e for e in level2.entering if e.unsafe == u.name]
        if not entries:
            continue
        total = sum(e.count for e in entries)
        lines += [
            f"### {u.name} ({u.category}): {_plural(total, 'possibility', 'possibilities')}",
            "",
            f"Unsafe when {{{format_condition(u.when)}}}.",
            "",
            "| action | possibilities | first example s | change to s' |",
            "|---|---:|---|---|",
        ]
        for e in entries:
            lines.append(
                f"| {e.action} | {e.count} | {_cell(space.format_state(e.example.source))} | "
                f"{_cell(space.format_change(e.example.source, e.example.target))} |")
        lines.append("")
    lines += ["", "## Actions that never apply", ""]
    if level2.never_applies:
        for name in level2.never_applies:
            a = model.action(name)
            lines.append(f"- {name}: needs {{{format_condition(a.pre) if a else ''}}}")
    else:
        lines.append("None: every action applies in some reachable state.")
    lines += [
        "",
        "## Actions as partial-state transitions (pre, a, post)",
        "",
        "| action | pre | post | always enters | may enter |",
        "|---|---|---|---|---|",
    ]
    for p in level2.partial:
        lines.append(
            f"| {p.action} | {_cell(format_condition(p.pre))} | "
            f"{_cell(format_condition(p.post))} | {', '.join(p.must_enter) or '-'} | "
            f"{', '.join(p.may_enter) or '-'} |")
    return "\n".join(lines).rstrip() + "\n"


_FLAG_TITLES = {
    "unsatisfied_precondition": "Preconditions no reachable state satisfies",
    "unused_postcondition": "Postconditions nothing uses",
    "unchecked_safety_change": "Safety-relevant changes without a check before them",
}


def hrrt3_report(model: Model, level3: Hrrt3Result, title: str | None = None) -> str:
    """Return the HRRT3 assumptions and flags of ``model`` as Markdown."""
    head = title or model.name
    relevant = model.safety_relevant()
    lines = [
        f"# HRRT3: assumptions of {head}",
        "",
        f"{_plural(len(level3.assumptions), 'action', 'actions')}, "
        f"{_plural(2 * len(level3.assumptions), 'assumption', 'assumptions')} "
        f"(w_pre and w_post of each action), {_plural(len(level3.flags), 'flag', 'flags')}.",
        f"Safety-relevant states: {', '.join(relevant) if relevant else 'none'}.",
        "",
        "| action | w_pre = ({s}, a) | w_post = (a, {s}) |",
        "|---|---|---|",
    ]
    for name, pre, post in level3.assumptions:
        lines.append(f"| {name} | {{{_cell(format_condition(pre))}}} | "
                     f"{{{_cell(format_condition(post))}}} |")
    for kind, heading in _FLAG_TITLES.items():
        flagged = level3.flagged(kind)
        lines += ["", f"## {heading} ({len(flagged)})", ""]
        if not flagged:
            lines.append("None.")
        for f in flagged:
            lines.append(f"- {f.summary}")
    return "\n".join(lines).rstrip() + "\n"


def summary_lines(level2: Hrrt2Result, level3: Hrrt3Result) -> Sequence[str]:
    """Return a few plain-text lines summarising both levels (for progress output)."""
    return (
        f"HRRT2: {level2.n_states} states, {level2.n_possibilities} possibilities, "
        f"{level2.n_entering} entering unsafe, {len(level2.never_applies)} never apply"
        + (" (bound reached)" if level2.truncated else ""),
        f"HRRT3: {2 * len(level3.assumptions)} assumptions, "
        + ", ".join(f"{len(level3.flagged(k))} {k.replace('_', ' ')}" for k in _FLAG_TITLES),
    )
