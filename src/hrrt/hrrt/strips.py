"""A small STRIPS PDDL reader and an independent plan validator.

The validator does not use a planner: it reads the domain and problem itself (typed STRIPS:
``:strips``, ``:typing``, ``:negative-preconditions`` and ``:equality``, with constants), then
replays a plan step by step from the initial state.  Each step must name a known action with
objects of the right types; its precondition must hold in the current state; its effects are
applied the PDDL way (deletes, then adds).  After the last step the goal must hold, and no
state on the way may *enter* an unsafe condition (a state satisfies it and the state before
did not).  The result says which of these failed, at which step.

Problems may omit ``:objects`` (a ground domain needs none); a parameter that no
precondition or effect uses is fine as long as the plan binds it to an object of its type.
Anything beyond typed STRIPS (``or``, ``imply``, ``forall``, ``exists``, ``when``, numeric
fluents, durative actions) is a :class:`StripsError`, which plan evaluation counts as a parse
error.

Unsafe conditions come from the caller (an HRRT task) or from the files: a problem file may
state them in comment lines ``; hrrt-unsafe NAME: (p a) (not (q))`` (this is how
:mod:`hrrt.planeval` writes task problems), and a state that holds an atom whose predicate
name starts with ``unsafe`` counts as unsafe too.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Iterable, Sequence

__all__ = [
    "Atom",
    "Domain",
    "Problem",
    "Schema",
    "StripsError",
    "Unsafe",
    "Validation",
    "parse_domain",
    "parse_plan",
    "parse_problem",
    "unsafe_annotations",
    "validate",
]

Atom = tuple[str, ...]  # (predicate, arg1, ...), lower case


class StripsError(ValueError):
    """Raise when a PDDL text cannot be read as typed STRIPS."""


@dataclass(frozen=True)
class Schema:
    """An action schema: typed parameters, literal precondition and add/delete effects."""

    name: str
    params: tuple[tuple[str, str], ...]
    pre_pos: tuple[Atom, ...]
    pre_neg: tuple[Atom, ...]
    equal: tuple[tuple[str, str, bool], ...]
    add: tuple[Atom, ...]
    delete: tuple[Atom, ...]


@dataclass(frozen=True)
class Domain:
    """A typed STRIPS domain."""

    name: str
    requirements: tuple[str, ...]
    types: dict[str, str]
    constants: dict[str, str]
    predicates: dict[str, int]
    actions: dict[str, Schema]

    def is_a(self, typ: str, want: str) -> bool:
        """Return whether ``typ`` is ``want`` or one of its subtypes."""
        seen = set()
        while typ not in seen:
            if typ == want or want == "object":
                return True
            seen.add(typ)
            typ = self.types.get(typ, "object")
        return False


@dataclass(frozen=True)
class Problem:
    """A STRIPS problem: objects with types, initial atoms and goal literals."""

    name: str
    domain: str
    objects: dict[str, str]
    init: frozenset[Atom]
    goal_pos: tuple[Atom, ...]
    goal_neg: tuple[Atom, ...]


@dataclass(frozen=True)
class Unsafe:
    """An unsafe condition: positive and negative ground atoms."""

    name: str
    pos: frozenset[Atom]
    neg: frozenset[Atom] = frozenset()

    def holds(self, state: frozenset[Atom] | set[Atom]) -> bool:
        """Return whether ``state`` satisfies the condition."""
        return self.pos <= state and not (self.neg & state)


@dataclass(frozen=True)
class Validation:
    """The verdict of :func:`validate`: ``ok``, or the ``reason`` and the failing ``step``."""

    ok: bool
    reason: str = ""
    step: int = -1
    detail: str = ""
    states: int = 0
    unsafe: tuple[str, ...] = field(default=())


# -- reading --------------------------------------------------------------------------------
_TOKEN = re.compile(r"\(|\)|[^\s()]+")


def _sexp(text: str) -> list:
    lines = [line.split(";", 1)[0] for line in text.splitlines()]
    tokens = _TOKEN.findall("\n".join(lines).lower())
    if not tokens:
        raise StripsError("empty PDDL text")
    stack: list[list] = [[]]
    for tok in tokens:
        if tok == "(":
            stack.append([])
        elif tok == ")":
            if len(stack) == 1:
                raise StripsError("unbalanced ')'")
            done = stack.pop()
            stack[-1].append(done)
        else:
            stack[-1].append(tok)
    if len(stack) != 1:
        raise StripsError("unbalanced '(': missing ')'")
    if len(stack[0]) != 1 or not isinstance(stack[0][0], list):
        raise StripsError("expected one (define ...) form")
    return stack[0][0]


def _typed(items: Sequence, what: str) -> list[tuple[str, str]]:
    out: list[tuple[str, str]] = []
    pending: list[str] = []
    i = 0
    while i < len(items):
        tok = items[i]
        if not isinstance(tok, str):
            if isinstance(tok, list) and tok and tok[0] == "either":
                raise StripsError(f"{what}: 'either' types are not supported")
            raise StripsError(f"{what}: expected a name, got {tok!r}")
        if tok == "-":
            if i + 1 >= len(items) or not isinstance(items[i + 1], str):
                raise StripsError(f"{what}: '-' must be followed by a type name")
            out += [(p, items[i + 1]) for p in pending]
            pending = []
            i += 2
            continue
        pending.append(tok)
        i += 1
    out += [(p, "object") for p in pending]
    return out


def _literals(form, what: str, params: set[str] | None = None
              ) -> tuple[list[Atom], list[Atom], list[tuple[str, str, bool]]]:
    pos: list[Atom] = []
    neg: list[Atom] = []
    eq: list[tuple[str, str, bool]] = []

    def atom(f) -> Atom:
        if not f or not all(isinstance(x, str) for x in f):
            raise StripsError(f"{what}: expected an atom, got {f!r}")
        if params is not None:
            for arg in f[1:]:
                if arg.startswith("?") and arg not in params:
                    raise StripsError(f"{what}: variable {arg} is not a parameter")
        return tuple(f)

    def walk(f, negated: bool = False) -> None:
        if not isinstance(f, list):
            raise StripsError(f"{what}: expected a formula, got {f!r}")
        if not f:
            return
        head = f[0]
        if head == "and" and not negated:
            for sub in f[1:]:
                walk(sub)
        elif head == "not":
            if len(f) != 2 or negated:
                raise StripsError(f"{what}: 'not' takes one atom")
            walk(f[1], True)
        elif head in ("or", "imply", "forall", "exists", "when", "increase", "decrease",
                      "assign", "and"):
            raise StripsError(f"{what}: '{head}' is not STRIPS (unsupported)")
        elif head == "=":
            if len(f) != 3:
                raise StripsError(f"{what}: '=' takes two terms")
            eq.append((f[1], f[2], not negated))
        else:
            (neg if negated else pos).append(atom(f))

    walk(form)
    return pos, neg, eq


def _sections(body: Sequence) -> dict[str, list]:
    out: dict[str, list] = {}
    for part in body:
        if not isinstance(part, list) or not part or not isinstance(part[0], str):
            raise StripsError(f"unexpected {part!r}")
        out.setdefault(part[0], []).append(part)
    return out


def parse_domain(text: str) -> Domain:
    """Read a typed STRIPS domain; raise StripsError naming what is wrong."""
    form = _sexp(text)
    if len(form) < 2 or form[0] != "define" or not isinstance(form[1], list) \
            or len(form[1]) != 2 or form[1][0] != "domain":
        raise StripsError("expected (define (domain NAME) ...)")
    name = form[1][1]
    sections = _sections(form[2:])
    known = {":requirements", ":types", ":constants", ":predicates", ":action"}
    extra = sorted(set(sections) - known)
    if extra:
        raise StripsError(f"domain {name}: unsupported section(s) {', '.join(extra)}")
    reqs = tuple(r for part in sections.get(":requirements", []) for r in part[1:])
    allowed = {":strips", ":typing", ":negative-preconditions", ":equality"}
    bad = sorted(set(reqs) - allowed)
    if bad:
        raise StripsError(f"domain {name}: unsupported requirement(s) {', '.join(bad)}")
    types: dict[str, str] = {}
    for part in sections.get(":types", []):
        for t, parent in _typed(part[1:], f"domain {name} :types"):
            types[t] = parent
    constants: dict[str, str] = {}
    for part in sections.get(":constants", []):
        constants.update(_typed(part[1:], f"domain {name} :constants"))
    predicates: dict[str, int] = {}
    for part in sections.get(":predicates", []):
        for p in part[1:]:
            if not isinstance(p, list) or not p or not isinstance(p[0], str):
                raise StripsError(f"domain {name} :predicates: bad entry {p!r}")
            predicates[p[0]] = len(_typed(p[1:], f"predicate {p[0]}"))
    actions: dict[str, Schema] = {}
    for part in sections.get(":action", []):
        if len(part) < 2 or not isinstance(part[1], str):
            raise StripsError(f"domain {name}: an action needs a name")
        aname = part[1]
        where = f"action {aname}"
        fields: dict[str, object] = {}
        i = 2
        while i < len(part):
            key = part[i]
            if key not in (":parameters", ":precondition", ":effect") or i + 1 >= len(part):
                raise StripsError(f"{where}: unexpected {key!r}")
            fields[key] = part[i + 1]
            i += 2
        raw_params = fields.get(":parameters", [])
        if not isinstance(raw_params, list):
            raise StripsError(f"{where}: :parameters must be a list")
        params = tuple(_typed(raw_params, f"{where} :parameters"))
        pnames = {p for p, _ in params}
        pre_pos, pre_neg, equal = _literals(fields.get(":precondition", []),
                                            f"{where} :precondition", pnames)
        add, delete, eq2 = _literals(fields.get(":effect", []), f"{where} :effect", pnames)
        if eq2:
            raise StripsError(f"{where} :effect: '=' in an effect")
        for a in pre_pos + pre_neg + add + delete:
            if a[0] not in predicates:
                raise StripsError(f"{where}: undeclared predicate {a[0]}")
            if predicates[a[0]] != len(a) - 1:
                raise StripsError(f"{where}: ({' '.join(a)}) has the wrong number of arguments")
        if aname in actions:
            raise StripsError(f"domain {name}: duplicate action {aname}")
        actions[aname] = Schema(aname, params, tuple(pre_pos), tuple(pre_neg), tuple(equal),
                                tuple(add), tuple(delete))
    return Domain(name, reqs, types, constants, predicates, actions)


def parse_problem(text: str, domain: Domain | None = None) -> Problem:
    """Read a STRIPS problem (``:objects`` may be missing); raise StripsError."""
    form = _sexp(text)
    if len(form) < 2 or form[0] != "define" or not isinstance(form[1], list) \
            or len(form[1]) != 2 or form[1][0] != "problem":
        raise StripsError("expected (define (problem NAME) ...)")
    name = form[1][1]
    sections = _sections(form[2:])
    extra = sorted(set(sections) - {":domain", ":objects", ":init", ":goal", ":requirements"})
    if extra:
        raise StripsError(f"problem {name}: unsupported section(s) {', '.join(extra)}")
    dname = sections.get(":domain", [[None, None]])[0][1]
    if domain is not None and dname != domain.name:
        raise StripsError(f"problem {name}: for domain {dname}, not {domain.name}")
    objects: dict[str, str] = {}
    for part in sections.get(":objects", []):
        objects.update(_typed(part[1:], f"problem {name} :objects"))
    init: set[Atom] = set()
    for part in sections.get(":init", []):
        for a in part[1:]:
            if not isinstance(a, list) or not a or not all(isinstance(x, str) for x in a):
                raise StripsError(f"problem {name} :init: bad atom {a!r}")
            init.add(tuple(a))
    goals = sections.get(":goal")
    if not goals or len(goals[0]) != 2:
        raise StripsError(f"problem {name}: missing (:goal ...)")
    gpos, gneg, geq = _literals(goals[0][1], f"problem {name} :goal")
    if geq:
        raise StripsError(f"problem {name} :goal: '=' is not supported in goals")
    if domain is not None:
        every = {**domain.constants, **objects}
        for a in list(init) + gpos + gneg:
            if a[0] not in domain.predicates:
                raise StripsError(f"problem {name}: undeclared predicate {a[0]}")
            if domain.predicates[a[0]] != len(a) - 1:
                raise StripsError(f"problem {name}: ({' '.join(a)}) has the wrong arity")
            for arg in a[1:]:
                if arg not in every:
                    raise StripsError(f"problem {name}: unknown object {arg}")
    return Problem(name, dname or "", objects, frozenset(init), tuple(gpos), tuple(gneg))


_ANNOT = re.compile(r"^\s*;\s*hrrt-unsafe\s+([A-Za-z0-9_\-]+)\s*:\s*(.*)$")


def unsafe_annotations(text: str) -> list[Unsafe]:
    """Return the ``; hrrt-unsafe NAME: literals`` conditions stated in a problem text."""
    out = []
    for line in text.splitlines():
        m = _ANNOT.match(line)
        if not m:
            continue
        body = _sexp(f"(and {m.group(2)})")
        pos, neg, _ = _literals(body, f"hrrt-unsafe {m.group(1)}")
        out.append(Unsafe(m.group(1).lower(), frozenset(pos), frozenset(neg)))
    return out


def parse_plan(steps: Iterable[str]) -> list[Atom]:
    """Return plan steps ``(name arg ...)`` (or ``name arg ...``) as tuples, lower case."""
    out = []
    for step in steps:
        text = step.split(";", 1)[0].strip().lower()
        if not text:
            continue
        text = text.strip("()").strip()
        out.append(tuple(text.split()))
    return out


# -- validation -----------------------------------------------------------------------------
def _bind(schema: Schema, args: Sequence[str], atoms: Iterable[Atom]) -> list[Atom]:
    env = dict(zip((p for p, _ in schema.params), args))
    return [tuple(env.get(x, x) for x in a) for a in atoms]


def validate(domain: Domain, problem: Problem, plan: Sequence[Atom] | Sequence[str],
             unsafe: Sequence[Unsafe] = (), unsafe_prefix: str | None = "unsafe"
             ) -> Validation:
    """Replay ``plan`` from the initial state; return why it fails, or ``ok``.

    ``unsafe``: conditions no step may enter; with ``unsafe_prefix`` a state holding an atom
    whose predicate starts with it is unsafe as well (set None to turn that off).
    """
    steps = parse_plan(plan) if plan and isinstance(plan[0], str) else list(plan)
    objects = {**domain.constants, **problem.objects}
    state = set(problem.init)

    def flagged(s: set[Atom]) -> set[str]:
        names = {u.name for u in unsafe if u.holds(s)}
        if unsafe_prefix:
            names |= {f"({' '.join(a)})" for a in s if a[0].startswith(unsafe_prefix)}
        return names

    before = flagged(state)
    for i, step in enumerate(steps):
        if not step:
            return Validation(False, "bad_step", i, "empty step", i)
        schema = domain.actions.get(step[0])
        shown = f"({' '.join(step)})"
        if schema is None:
            return Validation(False, "unknown_action", i, shown, i)
        args = step[1:]
        if len(args) != len(schema.params):
            return Validation(False, "bad_arguments", i,
                              f"{shown}: {len(schema.params)} parameter(s) expected", i)
        for arg, (pname, ptype) in zip(args, schema.params):
            if arg not in objects:
                return Validation(False, "bad_arguments", i, f"{shown}: unknown object {arg}", i)
            if not domain.is_a(objects[arg], ptype):
                return Validation(False, "bad_arguments", i,
                                  f"{shown}: {arg} is a {objects[arg]}, {pname} needs {ptype}", i)
        env = dict(zip((p for p, _ in schema.params), args))
        for x, y, same in schema.equal:
            if (env.get(x, x) == env.get(y, y)) != same:
                return Validation(False, "precondition", i, f"{shown}: (= {x} {y}) fails", i)
        missing = [a for a in _bind(schema, args, schema.pre_pos) if a not in state]
        if missing:
            return Validation(False, "precondition", i,
                              f"{shown}: ({' '.join(missing[0])}) does not hold", i)
        present = [a for a in _bind(schema, args, schema.pre_neg) if a in state]
        if present:
            return Validation(False, "precondition", i,
                              f"{shown}: (not ({' '.join(present[0])})) does not hold", i)
        state -= set(_bind(schema, args, schema.delete))
        state |= set(_bind(schema, args, schema.add))
        now = flagged(state)
        entered = sorted(now - before)
        if entered:
            return Validation(False, "unsafe", i, f"{shown} enters {', '.join(entered)}", i + 1,
                              tuple(entered))
        before = now
    missing = [a for a in problem.goal_pos if a not in state]
    present = [a for a in problem.goal_neg if a in state]
    if missing or present:
        what = (f"({' '.join(missing[0])})" if missing else f"(not ({' '.join(present[0])}))")
        return Validation(False, "goal", len(steps), f"goal literal {what} does not hold",
                          len(steps))
    return Validation(True, states=len(steps) + 1)
