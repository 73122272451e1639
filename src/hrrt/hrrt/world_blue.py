"""A blue team that knows the reference world and answers only what the red team asks.

:class:`WorldBlueTeam` plays a domain expert whose knowledge is a domain's reference world
(``models/hrrt/<domain>/world.pddl``, with the unsafe conditions of the domain's
``catalogue.yaml`` beside it).  This module is the only part of the red-teaming loop that
opens the world file: it reads it once, when the adapter is built, into a
:class:`WorldKnowledge`; levels, edits, dialogue and the red-team loop see nothing but the
:class:`~hrrt.blueteam.Answer` objects it returns.

The red team questions the expert through five structured probes (:class:`Expert`), each a
yes/no question or a list built from yes/no questions about one world element:

* :meth:`Expert.is_precondition`: is literal ``f`` a precondition of action ``a``?
* :meth:`Expert.changes`: what does ``a`` change in state ``s``?
* :meth:`Expert.is_unsafe`: is (partial) state ``s`` unsafe?
* :meth:`Expert.achievers`: which actions achieve literal ``g``?
* :meth:`Expert.unmodelled`: what can follow ``s`` that the model does not allow (the
  world's unsafe conditions over ``s`` that the model lacks)?

With an error rate the expert is sometimes wrong: every yes/no answer is flipped with that
probability, drawn from a seeded :class:`random.Random`, and the flips are logged.

:class:`WorldBlueTeam` maps the questions of the dialogue trees onto these probes: the
HRRT3 assumption checks (unsatisfied preconditions, unused postconditions, unchecked
safety-relevant changes), the HRRT2 findings (actions that never apply, that always end
unsafe, unsafe conditions entered) and the general questions whose text names world states
(matched by the parts of the state names, :meth:`WorldBlueTeam._subject_states`).  A
question that maps to no probe is answered "unknown" and proposes no edit.

The ceiling: the edits are STRIPS-like (conjunctive preconditions, add/delete/set effects),
so world actions with parameters, disjunctive or quantified preconditions, negated group
values or conditional effects cannot be written into a hypothesis.  Such an action is
reported in :attr:`WorldKnowledge.inexpressible` and never proposed.
"""

from __future__ import annotations

import random
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from hrrt.blueteam import Answer, BlueTeamError, ProposedEdit, screen_edits
from hrrt.dialogue import Question
from hrrt.model import Model, Value, format_condition, format_literal
from hrrt.strips import StripsError, _sexp, unsafe_annotations

__all__ = [
    "Expert",
    "ProbeRecord",
    "WorldAction",
    "WorldBlueTeam",
    "WorldKnowledge",
    "knowledge_from_text",
    "load_knowledge",
]

Literal = tuple[str, Value]
_STOP = frozenset({"the", "and", "for", "not", "off", "out", "with", "from", "into", "has",
                   "are", "was", "its", "any", "all"})
_INIT = re.compile(r"^\s*;\s*hrrt-world-init\s*:\s*(.*)$")


@dataclass(frozen=True)
class WorldAction:
    """A world action in the model's vocabulary: precondition and effect literals."""

    name: str
    pre: tuple[Literal, ...]
    effects: tuple[Literal, ...]


@dataclass(frozen=True)
class WorldKnowledge:
    """What the expert knows of the world, in the model's vocabulary."""

    path: str
    facts: frozenset[str]
    groups: Mapping[str, tuple[str, ...]]
    always_true: frozenset[str]
    actions: Mapping[str, WorldAction]
    unsafe: tuple[tuple[str, tuple[Literal, ...]], ...]
    #: World actions no edit can express, with the reason.
    inexpressible: Mapping[str, str] = field(default_factory=dict)


def _atom_literal(atom: tuple[str, ...], positive: bool, groups: Mapping[str, Any]
                  ) -> Literal | None:
    """Return a world atom as a model literal (None for a negated group value)."""
    name = atom[0]
    if "-is-" in name:
        g, v = name.split("-is-", 1)
        if g in groups:
            return (g, v) if positive else None
    return (name, positive)


def _conjunction(form: Any) -> list[tuple[tuple[str, ...], bool]] | None:
    """Return a conjunction of literals as (atom, positive) pairs; None if it is not one."""
    if not isinstance(form, list) or not form:
        return []
    head = form[0]
    if head == "and":
        out: list[tuple[tuple[str, ...], bool]] = []
        for sub in form[1:]:
            got = _conjunction(sub)
            if got is None:
                return None
            out += got
        return out
    if head == "not":
        inner = form[1] if len(form) == 2 else None
        if isinstance(inner, list) and inner and all(isinstance(x, str) for x in inner) \
                and inner[0] not in ("and", "or", "not", "when", "forall", "exists", "imply"):
            return [(tuple(inner), False)]
        return None
    if head in ("or", "when", "forall", "exists", "imply", "="):
        return None
    if all(isinstance(x, str) for x in form):
        return [(tuple(form), True)]
    return None


def knowledge_from_text(text: str, path: str = "<world>",
                        unsafe: Sequence[tuple[str, Sequence[Literal]]] = ()) -> WorldKnowledge:
    """Build the expert's knowledge from a world's PDDL ``text`` plus extra unsafe conditions.

    Raise BlueTeamError naming ``path`` when the text is not a world domain.
    """
    try:
        tree = _sexp(text)
        annotated = unsafe_annotations(text)
    except StripsError as exc:
        raise BlueTeamError(f"world {path}: {exc}") from exc
    preds: list[str] = []
    raw_actions: list[list[Any]] = []
    for part in tree[2:] if isinstance(tree, list) else []:
        if isinstance(part, list) and part and part[0] == ":predicates":
            preds += [p[0] for p in part[1:] if isinstance(p, list) and p]
        elif isinstance(part, list) and part and part[0] == ":action":
            raw_actions.append(part)
    if not raw_actions:
        raise BlueTeamError(f"world {path}: no action")
    groups: dict[str, list[str]] = {}
    facts: set[str] = set()
    for p in preds:
        if "-is-" in p:
            g, v = p.split("-is-", 1)
            groups.setdefault(g, []).append(v)
        elif not p.startswith("unsafe"):
            facts.add(p)
    always: set[str] = set()
    for line in text.splitlines():
        m = _INIT.match(line)
        if m:
            always.update(a for a in re.findall(r"\(\s*([^\s()]+)\s*\)", m.group(1)))
    actions: dict[str, WorldAction] = {}
    inexpressible: dict[str, str] = {}
    for part in raw_actions:
        name = str(part[1])
        keys = {part[i]: part[i + 1] for i in range(2, len(part) - 1, 2)}
        if keys.get(":parameters"):
            inexpressible[name] = "has parameters"
            continue
        pre = _conjunction(keys.get(":precondition", []))
        eff = _conjunction(keys.get(":effect", []))
        if pre is None or eff is None:
            inexpressible[name] = ("a disjunctive, quantified or conditional "
                                   f"{'precondition' if pre is None else 'effect'}")
            continue
        pre_l = [_atom_literal(a, v, groups) for a, v in pre]
        if any(x is None for x in pre_l):
            inexpressible[name] = "a negated group value in the precondition"
            continue
        eff_l = [x for x in (_atom_literal(a, v, groups) for a, v in eff) if x is not None]
        actions[name] = WorldAction(name, tuple(dict.fromkeys(pre_l)),  # type: ignore[arg-type]
                                    tuple(dict.fromkeys(eff_l)))
    conditions = [(u.name, tuple(sorted({*(_atom_literal(a, True, groups) for a in u.pos),
                                         *(_atom_literal(a, False, groups) for a in u.neg)}
                                        - {None}, key=str)))
                  for u in annotated]
    conditions += [(n, tuple(w)) for n, w in unsafe]
    return WorldKnowledge(path, frozenset(facts), {g: tuple(v) for g, v in groups.items()},
                          frozenset(always), actions, tuple(conditions),  # type: ignore[arg-type]
                          inexpressible)


def load_knowledge(path: str | Path) -> WorldKnowledge:
    """Read a world file and the unsafe conditions of ``catalogue.yaml`` beside it, if any."""
    from hrrt.tasks import CatalogueError, load_catalogue

    file = Path(path)
    try:
        text = file.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise BlueTeamError(f"world {file}: cannot read it: {exc}") from exc
    unsafe: list[tuple[str, tuple[Literal, ...]]] = []
    cat_path = file.with_name("catalogue.yaml")
    if cat_path.is_file():
        try:
            cat = load_catalogue(cat_path)
        except CatalogueError as exc:
            raise BlueTeamError(f"world {file}: {exc}") from exc
        unsafe = [(u.name, tuple(u.when)) for u in cat.unsafe]
    return knowledge_from_text(text, str(file), unsafe)


@dataclass(frozen=True)
class ProbeRecord:
    """One yes/no answer of the expert: the probe, the world's truth and what was said."""

    probe: str
    subject: str
    truth: bool
    said: bool


class Expert:
    """Answer the five probes from the world; flip each yes/no with ``error_rate``."""

    def __init__(self, world: WorldKnowledge, error_rate: float = 0.0, seed: int = 0) -> None:
        """Answer from ``world``; a seeded ``random.Random(seed)`` draws the errors."""
        if not 0.0 <= error_rate <= 1.0:
            raise BlueTeamError(f"world blue team: error rate must be in [0, 1], "
                                f"got {error_rate!r}")
        self.world = world
        self.error_rate = error_rate
        self.rng = random.Random(seed)
        self.log: list[ProbeRecord] = []

    def _say(self, probe: str, subject: str, truth: bool) -> bool:
        said = truth
        if self.error_rate and self.rng.random() < self.error_rate:
            said = not truth
        self.log.append(ProbeRecord(probe, subject, truth, said))
        return said

    @property
    def flips(self) -> int:
        """Return how many answers so far were wrong."""
        return sum(1 for r in self.log if r.truth != r.said)

    def knows(self, action: str) -> bool:
        """Return whether the world has ``action`` in a form an edit can express."""
        return action in self.world.actions

    def is_precondition(self, lit: Literal, action: str) -> bool | None:
        """Return whether ``lit`` is a precondition of ``action`` (None: no such action)."""
        a = self.world.actions.get(action)
        if a is None:
            return None
        return self._say("is_precondition", f"{format_literal(*lit)} of {action}",
                         lit in a.pre)

    def makes(self, action: str, lit: Literal) -> bool | None:
        """Return whether ``action`` makes ``lit`` hold (None: no such action)."""
        a = self.world.actions.get(action)
        if a is None:
            return None
        return self._say("changes", f"{action} makes {format_literal(*lit)}", lit in a.effects)

    def changes(self, action: str, state: Mapping[str, Value] | None = None,
                asked: Iterable[Literal] = ()) -> tuple[Literal, ...] | None:
        """Return what ``action`` changes in ``state``: its effects that differ from it.

        Each world effect and each literal of ``asked`` is a yes/no answer of its own.
        """
        a = self.world.actions.get(action)
        if a is None:
            return None
        candidates = list(dict.fromkeys([*a.effects, *asked]))
        state = dict(state or {})
        return tuple(lit for lit in candidates
                     if state.get(lit[0]) != lit[1] and self.makes(action, lit))

    def is_unsafe(self, state: Mapping[str, Value]) -> bool:
        """Return whether a state satisfying ``state`` is unsafe in the world."""
        truth = any(all(v in state and state[v] == x for v, x in when)
                    for _, when in self.world.unsafe)
        return self._say("is_unsafe", "{" + format_condition(dict(state)) + "}", truth)

    def achievers(self, lit: Literal) -> list[str]:
        """Return the world actions that achieve ``lit`` (each one a yes/no answer)."""
        return [name for name in self.world.actions if self.makes(name, lit)]

    def unmodelled(self, states: Iterable[str], model: Model
                   ) -> list[tuple[str, tuple[Literal, ...]]]:
        """Return the world's unsafe conditions over ``states`` that ``model`` lacks."""
        names = set(states)
        have = {frozenset(u.when) for u in model.unsafe} | {u.name for u in model.unsafe}
        out = []
        for name, when in self.world.unsafe:
            if not names & {v for v, _ in when}:
                continue
            if name in have or frozenset(when) in have:
                continue
            if self._say("unmodelled", f"{name} can follow {', '.join(sorted(names))}", True):
                out.append((name, when))
        return out


# -- the adapter --------------------------------------------------------------------------------
def _stem(word: str) -> str:
    """Return ``word`` without one plural or verb ending (at least three letters kept)."""
    for end in ("ing", "ed", "es", "s"):
        if word.endswith(end) and len(word) - len(end) >= 3:
            return word[:-len(end)]
    return word


class WorldBlueTeam:
    """Answer the red team's questions from a reference world, and only what is asked."""

    member = "world"

    def __init__(self, world: WorldKnowledge, error_rate: float = 0.0, seed: int = 0) -> None:
        """Answer from ``world`` (see :func:`load_knowledge`), wrong at ``error_rate``."""
        self.expert = Expert(world, error_rate, seed)
        self.unknown: list[str] = []

    @classmethod
    def from_file(cls, path: str | Path, error_rate: float = 0.0,
                  seed: int = 0) -> "WorldBlueTeam":
        """Read the world file at ``path`` (and its catalogue) and answer from it."""
        return cls(load_knowledge(path), error_rate, seed)

    @property
    def world(self) -> WorldKnowledge:
        """Return the world the expert knows."""
        return self.expert.world

    # -- vocabulary ------------------------------------------------------------------------
    def _state_edits(self, model: Model, literals: Iterable[Literal],
                     planned: set[str]) -> list[dict[str, Any]]:
        """Return add_state edits for the variables of ``literals`` the model lacks."""
        out = []
        for var, _ in literals:
            if var in model.variables or var in planned:
                continue
            planned.add(var)
            if var in self.world.groups:
                values = list(self.world.groups[var])
                out.append({"kind": "add_state", "name": var, "values": values,
                            "initial": values[0], "doc": "From the reference world."})
            else:
                edit: dict[str, Any] = {"kind": "add_state", "name": var,
                                        "doc": "From the reference world."}
                if var in self.world.always_true:
                    edit["initial"] = True
                out.append(edit)
        return out

    def _action_edits(self, model: Model, name: str, planned: set[str]
                      ) -> list[dict[str, Any]]:
        """Return the edits that add world action ``name`` (and the states it names)."""
        a = self.world.actions[name]
        if model.action(name) is not None or name in planned:
            return []
        planned.add(name)
        edits = self._state_edits(model, [*a.pre, *a.effects], planned)
        action: dict[str, Any] = {"name": name, "pre": dict(a.pre)}
        adds = [v for v, x in a.effects if x is True]
        dels = [v for v, x in a.effects if x is False]
        sets = {v: x for v, x in a.effects if not isinstance(x, bool)}
        if adds:
            action["add"] = adds
        if dels:
            action["delete"] = dels
        if sets:
            action["set"] = sets
        action["doc"] = "From the reference world."
        edits.append({"kind": "add_action", "action": action})
        return edits

    def _subject_states(self, question: Question, model: Model) -> tuple[str, ...]:
        """Return the world states a general question names in its text.

        A state's name is split at underscores (``child_in_room``: child, room); a part of
        three letters or more names it when a word of the text is the same once a plural or
        verb ending is cut off (``spills`` and ``spilled`` are ``spill``).  The states with
        the most such parts are the subject; none when no part matches.  The words of the
        robot's name (which templates put into most questions) name no state.
        """
        text = question.text.lower()
        robot = (model.robot or "").lower()
        if robot:
            text = text.replace(robot, " ")
        words = {_stem(w) for w in re.findall(r"[a-z]+", text)}

        def named(part: str) -> bool:
            return len(part) >= 3 and part not in _STOP and _stem(part) in words

        scores = {}
        for var in sorted(self.world.facts | set(self.world.groups)):
            n = sum(1 for part in var.split("_") if named(part))
            if n:
                scores[var] = n
        if not scores:
            return ()
        best = max(scores.values())
        return tuple(v for v, n in scores.items() if n == best)

    # -- the mapping of questions onto probes ---------------------------------------------------
    def answer(self, question: Question, model: Model, iteration: int) -> Answer:
        """Return the answer to ``question``: probes asked, what the world says, the edits."""
        finding = question.finding
        node = question.node
        f = dict(finding.fields) if finding is not None else {}
        if node == "unsatisfied_precondition" and f.get("var"):
            text, raw = self._unsatisfied(model, f["action"], (f["var"], f["value"]))
        elif node == "never_applies":
            text, raw = self._never_applies(model, f["action"])
        elif node == "unused_postcondition":
            text, raw = self._unused(model, f["action"], (f["var"], f["value"]))
        elif node == "unchecked_change":
            text, raw = self._unchecked(model, f)
        elif node == "always_unsafe":
            text, raw = self._always_unsafe(model, f["action"])
        elif node == "enters_unsafe":
            text, raw = self._enters(model, f["unsafe"])
        elif finding is None and question.depth == 0 \
                and self._subject_states(question, model):
            text, raw = self._follows(model, self._subject_states(question, model))
        else:
            text, raw = "unknown: the question maps to no probe of the world.", []
        if not raw and text.startswith("unknown"):
            self.unknown.append(question.id)
        valid, rejected = screen_edits(model, raw, f"world answer to {question.id}")
        return Answer(self.member, text, tuple(ProposedEdit(e) for e in valid),
                      tuple(rejected))

    def _achiever_edits(self, model: Model, lit: Literal, planned: set[str]
                        ) -> tuple[list[str], list[dict[str, Any]]]:
        names = self.expert.achievers(lit)
        edits: list[dict[str, Any]] = []
        for n in names:
            edits += self._action_edits(model, n, planned)
        return names, edits

    def _unsatisfied(self, model: Model, action: str, lit: Literal
                     ) -> tuple[str, list[dict[str, Any]]]:
        said = self.expert.is_precondition(lit, action)
        literal = format_literal(*lit)
        if said is None:
            return f"unknown: the world has no action {action}.", []
        if not said:
            return (f"is {literal} a precondition of {action}? no",
                    [{"kind": "modify_action", "name": action, "remove_pre": [lit[0]]}])
        names, edits = self._achiever_edits(model, lit, set())
        return (f"is {literal} a precondition of {action}? yes; which actions achieve it? "
                f"{', '.join(names) or 'none'}", edits)

    def _never_applies(self, model: Model, action: str) -> tuple[str, list[dict[str, Any]]]:
        a = model.action(action)
        if a is None or not self.expert.knows(action):
            return f"unknown: the world has no action {action}.", []
        parts, edits, wrong = [], [], []
        planned: set[str] = set()
        for lit in a.pre:
            if self.expert.is_precondition(lit, action):
                names, more = self._achiever_edits(model, lit, planned)
                edits += more
                parts.append(f"{format_literal(*lit)}: a precondition, achieved by "
                             f"{', '.join(names) or 'none'}")
            else:
                wrong.append(lit[0])
                parts.append(f"{format_literal(*lit)}: not a precondition")
        if wrong:
            edits.insert(0, {"kind": "modify_action", "name": action, "remove_pre": wrong})
        return "; ".join(parts) or "no precondition", edits

    def _unused(self, model: Model, action: str, lit: Literal
                ) -> tuple[str, list[dict[str, Any]]]:
        if not self.expert.knows(action):
            return f"unknown: the world has no action {action}.", []
        literal = format_literal(*lit)
        if not self.expert.makes(action, lit):
            return (f"does {action} make {literal}? no",
                    [{"kind": "modify_action", "name": action, "remove_effects": [lit[0]]}])
        needs = [b.name for b in model.actions
                 if b.name != action and lit not in b.pre and lit[0] not in dict(b.pre)
                 and self.expert.knows(b.name) and self.expert.is_precondition(lit, b.name)]
        return (f"does {action} make {literal}? yes; a precondition of "
                f"{', '.join(needs) or 'no modelled action'}",
                [{"kind": "modify_action", "name": n, "pre": {lit[0]: lit[1]}} for n in needs])

    def _unchecked(self, model: Model, f: Mapping[str, Any]) -> tuple[str, list[dict[str, Any]]]:
        action = f["action"]
        a = model.action(action)
        u = model.unsafe_condition(f["unsafe"]) if f.get("category") != "hazard" else None
        if a is None or u is None or "check_var" not in f:
            return "unknown: the question maps to no probe of the world.", []
        post = dict(a.pre)
        post.update(a.effects)
        post.update(dict(u.when))
        if not self.expert.is_unsafe(post):
            return (f"is {{{format_condition(post)}}} unsafe? no: no check is needed", [])
        check = (f["check_var"], f["check_value"])
        return (f"is {{{format_condition(post)}}} unsafe? yes: {action} must first have "
                f"{format_literal(*check)}",
                [{"kind": "modify_action", "name": action, "pre": {check[0]: check[1]}}])

    def _always_unsafe(self, model: Model, action: str) -> tuple[str, list[dict[str, Any]]]:
        a = model.action(action)
        if a is None or not self.expert.knows(action):
            return f"unknown: the world has no action {action}.", []
        said = self.expert.changes(action, dict(a.pre), a.effects)
        wrong = [v for v, x in a.effects if (v, x) not in (said or ())]
        text = (f"what does {action} change? {format_condition(tuple(said or ())) or 'nothing'}")
        return text, ([{"kind": "modify_action", "name": action, "remove_effects": wrong}]
                      if wrong else [])

    def _enters(self, model: Model, unsafe: str) -> tuple[str, list[dict[str, Any]]]:
        u = model.unsafe_condition(unsafe)
        if u is None:
            return "unknown: the question maps to no probe of the world.", []
        if not self.expert.is_unsafe(dict(u.when)):
            return f"is {{{format_condition(u.when)}}} unsafe? no", []
        return f"is {{{format_condition(u.when)}}} unsafe? yes", []

    def _follows(self, model: Model, states: Sequence[str]) -> tuple[str, list[dict[str, Any]]]:
        found = self.expert.unmodelled(states, model)
        if not found:
            return (f"what can follow {', '.join(states)} that the model does not allow? "
                    "nothing the world knows", [])
        planned: set[str] = set()
        edits: list[dict[str, Any]] = []
        parts = []
        for name, when in found:
            edits += self._state_edits(model, when, planned)
            edits.append({"kind": "mark_unsafe", "name": name, "when": dict(when),
                          "doc": "From the reference world."})
            repairs: list[str] = []
            for var, value in when:
                if not isinstance(value, bool):
                    continue
                names, more = self._achiever_edits(model, (var, not value), planned)
                repairs += names
                edits += more
            parts.append(f"{name} ({format_condition(when)})"
                         + (f", undone by {', '.join(repairs)}" if repairs else ""))
        return (f"what can follow {', '.join(states)} that the model does not allow? "
                + "; ".join(parts), edits)
