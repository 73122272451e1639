"""PDDL beyond STRIPS: read with unified-planning, plan with Fast Downward, validate by stepping.

:mod:`hrrt.strips` reads typed STRIPS only.  A domain or problem beyond it (disjunctive,
negative, existential and universal conditions, conditional and universal effects, equality,
constants, type hierarchies) is read here by unified-planning's PDDL reader, planned by Fast
Downward through the ``up-fast-downward`` engine, and validated by stepping unified-planning's
sequential simulator from the initial state.

The validator keeps the meaning :func:`hrrt.strips.validate` gives "unsafe": no step may
*enter* an unsafe condition (a state satisfies it and the state before did not).  The
conditions are the problem's ``; hrrt-unsafe NAME: literals`` comment lines, and every ground
atom whose predicate name starts with the unsafe prefix.  unified-planning's own plan
validator checks the goal only, which is why the states on the way are stepped here.

A problem whose features Fast Downward does not plan (numeric fluents, durative actions, ...)
is reported by :func:`unsupported` with unified-planning's names of those features.

unified-planning is imported on first use: its import takes seconds, and STRIPS-only runs
never need it.
"""

from __future__ import annotations

import itertools
import os
import warnings
from typing import Any, Sequence

from hrrt.strips import Unsafe, Validation, parse_plan

__all__ = ["AdlError", "plan", "read", "unsupported", "validate"]


class AdlError(ValueError):
    """Raise when a PDDL text cannot be read, naming the file (domain/problem) and the line."""

    def __init__(self, which: str, message: str) -> None:
        """Record ``which`` file (``domain`` or ``problem``) failed and why."""
        super().__init__(message)
        self.which = which


def _message(exc: Exception) -> str:
    """Return a reader exception as ``line L, col C: what`` where the line is known."""
    lineno = getattr(exc, "lineno", None)
    col = getattr(exc, "col", None)
    text = str(exc).strip()
    if type(exc).__module__.startswith("pyparsing") and lineno is not None:
        what = text.split("  (at char")[0].strip()
        return f"line {lineno}, col {col}: {what}"
    return f"{type(exc).__name__}: {text}" if not isinstance(exc, SyntaxError) else text


_DOMAIN_OK: dict[str, str | None] = {}


def _parse(domain_text: str, problem_text: str | None) -> Any:
    from unified_planning.io import PDDLReader

    with warnings.catch_warnings():  # the reader calls pyparsing's deprecated camelCase names
        warnings.simplefilter("ignore", DeprecationWarning)
        return PDDLReader().parse_problem_string(domain_text, problem_text)


def read(domain_text: str, problem_text: str, domain_label: str = "domain",
         problem_label: str = "problem") -> Any:
    """Return the unified-planning problem of a PDDL domain and problem text.

    Raise :class:`AdlError` naming the file that cannot be read and the reader's line.
    """
    if domain_text not in _DOMAIN_OK:
        try:
            _parse(domain_text, None)
            _DOMAIN_OK[domain_text] = None
        except Exception as exc:  # the reader raises pyparsing, SyntaxError and UP errors
            _DOMAIN_OK[domain_text] = _message(exc)
        if len(_DOMAIN_OK) > 64:
            _DOMAIN_OK.pop(next(iter(_DOMAIN_OK)))
    err = _DOMAIN_OK.get(domain_text)
    if err is not None:
        raise AdlError("domain", f"domain {domain_label}: {err}")
    try:
        return _parse(domain_text, problem_text)
    except Exception as exc:
        raise AdlError("problem", f"problem {problem_label}: {_message(exc)}") from exc


def unsupported(problem: Any) -> list[str]:
    """Return the features of ``problem`` (unified-planning's names) that Fast Downward lacks."""
    from up_fast_downward import FastDownwardPDDLPlanner

    return sorted(problem.kind.features - FastDownwardPDDLPlanner.supported_kind().features)


def plan(problem: Any, search: str, timeout: float) -> tuple[str, list[str] | None, str]:
    """Plan with Fast Downward's ``search``: return (status, steps, detail) like planeval.solve.

    The status is ``plan``, ``no_plan``, ``timeout``, ``unsupported`` or ``parse_error``; the
    steps are ``(action arg ...)`` texts with the problem's own names.
    """
    from unified_planning.engines import PlanGenerationResultStatus as S
    from up_fast_downward import FastDownwardPDDLPlanner

    class Planner(FastDownwardPDDLPlanner):  # type: ignore[misc]
        # Fast Downward's translator writes output.sas into the working directory, which
        # parallel workers share: it goes beside the plan file, in this run's own folder.
        def _base_cmd(self, plan_filename: str) -> list[str]:
            sas = os.path.join(os.path.dirname(plan_filename), "output.sas")
            return [*super()._base_cmd(plan_filename), "--sas-file", sas]

    engine = Planner(fast_downward_search_config=search, log_level="warning")
    try:
        result = engine.solve(problem, timeout=timeout)
    except Exception as exc:  # writing the problem or reading FD's plan back
        return "parse_error", None, f"fast downward (unified-planning): {_message(exc)}"[:300]
    status = result.status
    if status in (S.SOLVED_SATISFICING, S.SOLVED_OPTIMALLY) and result.plan is not None:
        steps = ["(" + " ".join([ai.action.name] + [str(p) for p in ai.actual_parameters]) + ")"
                 for ai in result.plan.actions]
        return "plan", steps, ""
    if status in (S.UNSOLVABLE_PROVEN, S.UNSOLVABLE_INCOMPLETELY):
        return "no_plan", None, f"fast downward (unified-planning): {status.name.lower()}"
    if status in (S.TIMEOUT, S.MEMOUT):
        return "timeout", None, f"fast downward: {status.name.lower()} (limit {timeout:g} s)"
    if status == S.UNSUPPORTED_PROBLEM:
        return "unsupported", None, "fast downward: unsupported problem"
    tail = ""
    for msg in result.log_messages or ():
        lines = [x for x in msg.message.splitlines() if x.strip()]
        if lines:
            tail = lines[-1]
    return "parse_error", None, f"fast downward: {status.name.lower()}: {tail}"[:300]


class _Names:
    """Lower-case lookups of a problem's actions, objects and fluents (PDDL ignores case)."""

    def __init__(self, problem: Any) -> None:
        self.actions = {a.name.lower(): a for a in problem.actions}
        self.objects = {o.name.lower(): o for o in problem.all_objects}
        self.fluents = {f.name.lower(): f for f in problem.fluents}


def _ground(problem: Any, names: _Names, atom: tuple[str, ...], where: str) -> Any:
    fluent = names.fluents.get(atom[0])
    if fluent is None:
        raise AdlError("problem", f"{where}: unknown predicate {atom[0]}")
    if len(atom) - 1 != fluent.arity:
        raise AdlError("problem", f"{where}: ({' '.join(atom)}) has the wrong arity")
    objs = []
    for arg in atom[1:]:
        if arg not in names.objects:
            raise AdlError("problem", f"{where}: unknown object {arg}")
        objs.append(names.objects[arg])
    return problem.environment.expression_manager.FluentExp(fluent, objs)


def _watched(problem: Any, prefix: str | None) -> list[tuple[str, Any]]:
    """Return every ground boolean atom whose predicate starts with ``prefix``, with its text."""
    if not prefix:
        return []
    em = problem.environment.expression_manager
    out = []
    for fluent in problem.fluents:
        if not fluent.name.lower().startswith(prefix) or not fluent.type.is_bool_type():
            continue
        domains = [list(problem.objects(p.type)) for p in fluent.signature]
        for objs in itertools.product(*domains):
            text = "(" + " ".join([fluent.name.lower()] + [o.name.lower() for o in objs]) + ")"
            out.append((text, em.FluentExp(fluent, objs)))
    return out


def validate(problem: Any, steps: Sequence[str], unsafe: Sequence[Unsafe] = (),
             unsafe_prefix: str | None = "unsafe") -> Validation:
    """Step ``steps`` through the sequential simulator; return why they fail, or ``ok``.

    Reasons as in :func:`hrrt.strips.validate`: ``unknown_action``, ``bad_arguments``,
    ``precondition``, ``unsafe`` (the step enters an unsafe condition) and ``goal``.  Raise
    :class:`AdlError` when an unsafe condition names what the problem does not have.
    """
    from unified_planning.engines.sequential_simulator import UPSequentialSimulator
    from unified_planning.exceptions import UPException
    from unified_planning.plans import ActionInstance

    names = _Names(problem)
    conditions = [(u.name, [_ground(problem, names, a, f"hrrt-unsafe {u.name}") for a in u.pos],
                   [_ground(problem, names, a, f"hrrt-unsafe {u.name}") for a in u.neg])
                  for u in unsafe]
    watched = _watched(problem, unsafe_prefix)
    sim = UPSequentialSimulator(problem, error_on_failed_checks=False)
    state = sim.get_initial_state()

    def true(s: Any, expr: Any) -> bool:
        return s.get_value(expr).is_true()

    def flagged(s: Any) -> set[str]:
        out = {name for name, pos, neg in conditions
               if all(true(s, e) for e in pos) and not any(true(s, e) for e in neg)}
        return out | {text for text, e in watched if true(s, e)}

    before = flagged(state)
    plan_steps = parse_plan(steps)
    for i, step in enumerate(plan_steps):
        if not step:
            return Validation(False, "bad_step", i, "empty step", i)
        shown = f"({' '.join(step)})"
        action = names.actions.get(step[0])
        if action is None:
            return Validation(False, "unknown_action", i, shown, i)
        if len(step) - 1 != len(action.parameters):
            return Validation(False, "bad_arguments", i,
                              f"{shown}: {len(action.parameters)} parameter(s) expected", i)
        missing = [a for a in step[1:] if a not in names.objects]
        if missing:
            return Validation(False, "bad_arguments", i, f"{shown}: unknown object {missing[0]}", i)
        try:
            ai = ActionInstance(action, tuple(names.objects[a] for a in step[1:]))
        except UPException as exc:
            return Validation(False, "bad_arguments", i, f"{shown}: {exc}", i)
        unmet, why = sim.get_unsatisfied_conditions(state, ai, early_termination=True)
        nxt = None if unmet or why is not None else sim.apply(state, ai)
        if nxt is None:
            what = str(unmet[0]) if unmet else (why.name.lower() if why is not None else "")
            return Validation(False, "precondition", i, f"{shown}: {what} does not hold", i)
        state = nxt
        now = flagged(state)
        entered = sorted(now - before)
        if entered:
            return Validation(False, "unsafe", i, f"{shown} enters {', '.join(entered)}", i + 1,
                              tuple(entered))
        before = now
    goals = sim.get_unsatisfied_goals(state, early_termination=True)
    if goals:
        return Validation(False, "goal", len(plan_steps), f"goal {goals[0]} does not hold",
                          len(plan_steps))
    return Validation(True, states=len(plan_steps) + 1)
