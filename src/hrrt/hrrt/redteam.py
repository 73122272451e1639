"""Iterate the HRRT levels 2, 3 and 4 over a model and keep every hypothesis M^0..M^N.

One iteration analyses the current hypothesis M^(i-1) with HRRT2 and HRRT3, asks the
questions of the dialogue tree that these findings (and the general questions) prompt,
and applies the blue team's approved edits; the result is M^i.  Questions already asked in
an earlier iteration are not asked again.  :func:`red_team` stops when an iteration adds no
edit (saturation) or after the given number of iterations.

The hypotheses are first-class: :class:`Hypotheses` is the "hybrid" set {M^0..M^N}, a
sequence of models with :meth:`Hypotheses.save` and :meth:`Hypotheses.load` of a directory
(``M<i>.yaml``, ``M<i>.domain.pddl``, ``M<i>.problem.<initial>.pddl`` and the index
``hypotheses.yaml``).  :func:`write_run` adds the per-iteration Markdown reports, the
changelog and the recorded session.  Outputs hold no timestamps and no absolute paths, so
the same inputs give byte-identical files.
"""

from __future__ import annotations

import hashlib
import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterator, Sequence, overload

from hrrt.blueteam import Answer, Approver, BlueTeam, Session, SessionEdit, SessionEntry
from hrrt.dialogue import DialogueNode, DialogueTree, Question, follow_ups, root_questions
from hrrt.dialogue import trees_for
from hrrt.edits import Edit, EditError, apply_edit, edit_from_dict
from hrrt.levels import (
    DEFAULT_BOUND,
    Finding,
    Hrrt2Result,
    Hrrt3Result,
    findings,
    hrrt2,
    hrrt2_report,
    hrrt3,
    hrrt3_report,
    summary_lines,
)
from hrrt.model import HistoryEntry, Model, dump_yaml, load_model, load_yaml_text
from hrrt.pddl import write_pddl

__all__ = [
    "EditOutcome",
    "Exchange",
    "Hypotheses",
    "HypothesesError",
    "Iteration",
    "RedTeamRun",
    "changelog",
    "clean_run_dir",
    "hrrt4_report",
    "load_level_snapshots",
    "question_level",
    "red_team",
    "write_level_snapshots",
    "write_run",
]

INDEX = "hypotheses.yaml"
INDEX_FORMAT = "hrrt-hypotheses/1"


class HypothesesError(ValueError):
    """Raise when a hypotheses directory is missing, incomplete or changed."""


@dataclass(frozen=True)
class EditOutcome:
    """What became of one proposed edit: ``applied``, ``declined`` or ``invalid``."""

    proposed: Any
    status: str
    summary: str
    reason: str = ""
    by: str = ""


@dataclass(frozen=True)
class Exchange:
    """One question, its answer and the outcome of every edit it proposed."""

    question: Question
    answer: Answer
    outcomes: tuple[EditOutcome, ...]

    @property
    def applied(self) -> tuple[EditOutcome, ...]:
        """Return the outcomes of the applied edits."""
        return tuple(o for o in self.outcomes if o.status == "applied")


@dataclass(frozen=True)
class Iteration:
    """One pass through HRRT2, HRRT3 and HRRT4: M^(index-1) analysed, M^index produced."""

    index: int
    model: Model
    level2: Hrrt2Result
    level3: Hrrt3Result
    findings: tuple[Finding, ...]
    exchanges: tuple[Exchange, ...]
    result: Model
    #: With ``level_snapshots``: (level, hypothesis after that level) for levels 2, 3 and 4.
    snapshots: tuple[tuple[int, Model], ...] = ()

    @property
    def n_applied(self) -> int:
        """Return the number of edits applied in this iteration."""
        return sum(len(x.applied) for x in self.exchanges)


class Hypotheses(Sequence[Model]):
    """The hybrid set of model hypotheses {M^0..M^N} of a red-teaming run."""

    def __init__(self, members: Sequence[Model], *, stop_reason: str = "",
                 iterations_run: int = 0) -> None:
        """Hold ``members`` (M^0 first); ``stop_reason`` is saturation or iterations."""
        if not members:
            raise HypothesesError("a hypotheses set needs at least M0")
        self.members = tuple(members)
        self.stop_reason = stop_reason
        self.iterations_run = iterations_run

    @overload
    def __getitem__(self, index: int) -> Model: ...

    @overload
    def __getitem__(self, index: slice) -> Sequence[Model]: ...

    def __getitem__(self, index: int | slice) -> Model | Sequence[Model]:
        """Return M^index (or a slice of the members)."""
        return self.members[index]

    def __len__(self) -> int:
        """Return the number of hypotheses."""
        return len(self.members)

    def __iter__(self) -> Iterator[Model]:
        """Iterate over M^0..M^N."""
        return iter(self.members)

    @property
    def latest(self) -> Model:
        """Return the last hypothesis M^N."""
        return self.members[-1]

    @property
    def names(self) -> tuple[str, ...]:
        """Return the hypothesis names M0..MN."""
        return tuple(f"M{i}" for i in range(len(self.members)))

    @property
    def saturated(self) -> bool:
        """Return whether the run stopped because an iteration added no edit."""
        return self.stop_reason == "saturation"

    def header(self, i: int) -> str:
        """Return the comment header of the hypothesis file of M^i."""
        model = self.members[i]
        if i == 0:
            return (f"HRRT model hypothesis M0 of {model.name}: the red-teamed input model, "
                    "as loaded.\nWritten by hrrt redteam; the format is described in "
                    "models/hrrt/README.md.")
        n = len(model.history) - len(self.members[i - 1].history)
        return (f"HRRT model hypothesis M{i} of {model.name}: M{i - 1} plus the {n} edit(s) "
                f"of iteration {i}.\nWritten by hrrt redteam; the provenance of every edit is "
                "in `history`.")

    def save(self, directory: str | os.PathLike[str]) -> list[Path]:
        """Write every hypothesis as YAML and PDDL plus the index; return the paths written."""
        out = Path(directory)
        out.mkdir(parents=True, exist_ok=True)
        paths: list[Path] = []
        entries = []
        for i, (name, model) in enumerate(zip(self.names, self.members)):
            yaml_path = model.save(out / f"{name}.yaml", self.header(i))
            pddl_paths = write_pddl(model, out, name)
            paths += [yaml_path, *pddl_paths]
            previous = len(self.members[i - 1].history) if i else len(model.history)
            entries.append({
                "name": name, "iteration": i, "file": yaml_path.name,
                "pddl": [p.name for p in pddl_paths],
                "edits": len(model.history) - previous,
                "sha256": hashlib.sha256(yaml_path.read_bytes()).hexdigest(),
            })
        index = {"format": INDEX_FORMAT, "model": self.members[0].name,
                 "stop": self.stop_reason or "none", "iterations_run": self.iterations_run,
                 "members": entries}
        index_path = out / INDEX
        index_path.write_text(
            "# Index of the model hypotheses M0..MN written by hrrt redteam "
            "(load with hrrt.redteam.Hypotheses.load).\n" + dump_yaml(index), encoding="utf-8")
        return [*paths, index_path]

    @classmethod
    def load(cls, directory: str | os.PathLike[str]) -> "Hypotheses":
        """Load the hypotheses of a directory written by :meth:`save`.

        Raise HypothesesError when the index is missing or malformed, or a hypothesis file
        is missing or changed since it was written (its sha256 differs).
        """
        root = Path(directory)
        index_path = root / INDEX
        if not index_path.is_file():
            raise HypothesesError(f"{root}: no {INDEX} (not a hypotheses directory)")
        data = load_yaml_text(index_path.read_text(encoding="utf-8"), str(index_path),
                              HypothesesError)
        if not isinstance(data, dict) or data.get("format") != INDEX_FORMAT:
            raise HypothesesError(f"{index_path}: format: expected {INDEX_FORMAT!r}")
        members_raw = data.get("members")
        if not isinstance(members_raw, list) or not members_raw:
            raise HypothesesError(f"{index_path}: members: expected a non-empty list")
        members = []
        for i, entry in enumerate(members_raw):
            where = f"{index_path}: members[{i}]"
            if not isinstance(entry, dict) or not isinstance(entry.get("file"), str):
                raise HypothesesError(f"{where}: expected a mapping with a file")
            path = root / entry["file"]
            if not path.is_file():
                raise HypothesesError(f"{where}.file: {path} is missing")
            digest = hashlib.sha256(path.read_bytes()).hexdigest()
            if entry.get("sha256") != digest:
                raise HypothesesError(f"{where}.sha256: {path.name} changed since it was "
                                      "written (re-run hrrt redteam)")
            members.append(load_model(path))
        iterations = data.get("iterations_run", 0)
        return cls(members, stop_reason=str(data.get("stop", "")),
                   iterations_run=iterations if isinstance(iterations, int) else 0)


@dataclass
class RedTeamRun:
    """The result of :func:`red_team`: hypotheses, iterations and the recorded session."""

    hypotheses: Hypotheses
    iterations: list[Iteration]
    session: Session
    source: str = "M0.yaml"

    @property
    def stop_reason(self) -> str:
        """Return why the run stopped: ``saturation`` or ``iterations``."""
        return self.hypotheses.stop_reason


Progress = Callable[[str], None]


def red_team(model: Model, blue: BlueTeam, approver: Approver, *, iterations: int = 5,
             trees: Sequence[DialogueTree] | None = None, bound: int = DEFAULT_BOUND,
             progress: Progress | None = None, session_header: str = "",
             level_snapshots: bool = False, session: Session | None = None) -> RedTeamRun:
    """Red-team ``model`` for at most ``iterations`` iterations and return the run.

    ``blue`` answers the questions, ``approver`` decides on every proposed edit, ``trees``
    are the dialogue trees (:func:`hrrt.dialogue.trees_for` of the model when None).
    Every applied edit records its provenance (question, finding, member, approver) in the
    new hypothesis's ``history``.

    With ``level_snapshots`` every iteration also keeps the hypothesis after each level
    (:func:`question_level`): the root questions are taken level by level (a stable sort:
    those prompted by HRRT2 findings, then HRRT3 findings, then the general questions of
    HRRT4, each with its follow-ups), and the working model is kept after the last question
    of each level.  For trees that list triggered questions before general ones (the shipped
    trees do) the order of the questions, and so the run, is the same as without.

    Each answer enters the run's session as soon as its edits are decided: in ``session``
    when given (``session_header`` is then not used), so a caller keeps the answers of a run
    that fails part-way, or in a new session.
    """
    if isinstance(iterations, bool) or not isinstance(iterations, int) or iterations < 1:
        raise ValueError(f"red_team(): iterations must be a positive integer, got {iterations!r}")
    say = progress or (lambda message: None)
    trees = list(trees) if trees is not None else trees_for(model)
    if session is None:
        session = Session(model.name, header=session_header)
    asked: set[str] = set()
    members = [model]
    records: list[Iteration] = []
    stop = "iterations"
    current = model
    for i in range(1, iterations + 1):
        say(f"iteration {i}/{iterations}: analysing M{i - 1}")
        level2 = hrrt2(current, bound)
        level3 = hrrt3(current, level2)
        found = tuple(findings(current, level2, level3))
        for line in summary_lines(level2, level3):
            say(f"iteration {i}/{iterations}: {line}")
        roots = root_questions(trees, current, found, asked)
        say(f"iteration {i}/{iterations}: HRRT4: {len(roots)} new question(s) "
            f"from {len(found)} finding(s)")
        state = {"model": current}
        exchanges: list[Exchange] = []

        def ask(node: DialogueNode, tree: DialogueTree, question: Question) -> None:
            asked.add(question.id)
            answer = blue.answer(question, state["model"], i)
            outcomes, entry_edits = _settle(question, answer, approver, state, i)
            exchanges.append(Exchange(question, answer, tuple(outcomes)))
            if answer.recorded:
                session.add(SessionEntry(question.id, answer.member, answer.text, entry_edits,
                                         i, question.text))
            applied = sum(1 for o in outcomes if o.status == "applied")
            say(f"iteration {i}/{iterations}: [{len(exchanges)}] {question.id}: "
                f"{applied} edit(s) applied"
                + ("" if answer.recorded else " (no recorded answer)"))
            for child, child_q in follow_ups(node, tree, question, state["model"],
                                             applied > 0, asked):
                ask(child, tree, child_q)

        snapshots: list[tuple[int, Model]] = []
        if level_snapshots:
            roots = sorted(roots, key=lambda r: question_level(r[2]))
            for level in (2, 3, 4):
                for node, tree, question in roots:
                    if question_level(question) == level:
                        ask(node, tree, question)
                snapshots.append((level, state["model"]))
        else:
            for node, tree, question in roots:
                ask(node, tree, question)
        record = Iteration(i, current, level2, level3, found, tuple(exchanges), state["model"],
                           tuple(snapshots))
        records.append(record)
        if record.n_applied == 0:
            stop = "saturation"
            say(f"iteration {i}/{iterations}: no new edit: saturation")
            break
        current = state["model"]
        members.append(current)
        say(f"iteration {i}/{iterations}: M{i} has {record.n_applied} new edit(s)")
    hypotheses = Hypotheses(members, stop_reason=stop, iterations_run=len(records))
    return RedTeamRun(hypotheses, records, session)


def question_level(question: Question) -> int:
    """Return the HRRT level a root question belongs to: its finding's level, 4 if general."""
    return question.finding.level if question.finding is not None else 4


def _subject(question: Question) -> str:
    finding = question.finding
    if finding is None:
        return "general question"
    basis = finding.context[0] if finding.context else finding.summary
    return f"{finding.id}: {basis}"


def _settle(question: Question, answer: Answer, approver: Approver, state: dict[str, Model],
            iteration: int) -> tuple[list[EditOutcome], list[SessionEdit]]:
    outcomes: list[EditOutcome] = []
    recorded: list[SessionEdit] = []
    for proposed in answer.edits:
        try:
            edit: Edit = edit_from_dict(proposed.data, f"answer to {question.id}")
            apply_edit(state["model"], edit)
        except EditError as exc:
            outcomes.append(EditOutcome(proposed.data, "invalid", _summary(proposed.data),
                                        str(exc)))
            recorded.append(SessionEdit(proposed.data, None, "", f"rejected: {exc}"))
            continue
        decision = approver.decide(question, edit, proposed, answer.member)
        if decision.approved:
            provenance = HistoryEntry(iteration, edit.kind, edit.target, edit.summary(),
                                      question.id, _subject(question), answer.member,
                                      decision.by)
            state["model"] = apply_edit(state["model"], edit, provenance)
            outcomes.append(EditOutcome(edit.to_dict(), "applied", edit.summary(), "",
                                        decision.by))
        else:
            outcomes.append(EditOutcome(edit.to_dict(), "declined", edit.summary(),
                                        decision.note, decision.by))
        recorded.append(SessionEdit(edit.to_dict(), decision.approved, decision.by,
                                    decision.note))
    for raw, reason in answer.rejected:
        outcomes.append(EditOutcome(raw, "invalid", _summary(raw), reason))
        recorded.append(SessionEdit(raw, None, "", f"rejected: {reason}"))
    return outcomes, recorded


def _summary(raw: Any) -> str:
    try:
        return edit_from_dict(raw).summary()
    except (EditError, KeyError, TypeError, AttributeError):
        return f"edit {str(raw)[:60]}"


# -- reports --------------------------------------------------------------------------------------
def hrrt4_report(iteration: Iteration) -> str:
    """Return the HRRT4 dialogue of one iteration as Markdown."""
    i = iteration.index
    counts = {"applied": 0, "declined": 0, "invalid": 0}
    for x in iteration.exchanges:
        for o in x.outcomes:
            counts[o.status] += 1
    members = sorted({x.answer.member for x in iteration.exchanges if x.answer.recorded})
    target = f"M{i}" if iteration.n_applied else f"M{i - 1} unchanged"
    lines = [
        f"# HRRT4: dialogue of iteration {i} (M{i - 1} -> {target})",
        "",
        f"{len(iteration.exchanges)} question(s); {sum(counts.values())} proposed edit(s): "
        f"{counts['applied']} applied, {counts['declined']} declined, "
        f"{counts['invalid']} invalid. Blue team: {', '.join(members) or 'none'}.",
    ]
    if not iteration.exchanges:
        lines += ["", "No new question: every question prompted by the findings was asked in an "
                      "earlier iteration."]
    for n, x in enumerate(iteration.exchanges, start=1):
        q = x.question
        origin = (f"HRRT{q.finding.level} {q.finding.kind}" if q.finding else "general question")
        lines += ["", f"## {n}. {q.id}", "",
                  f"Tree {q.tree}, node {q.node}{' (follow-up)' if q.depth else ''}; "
                  f"prompted by {origin}."]
        if q.context:
            lines += ["", "Context:", ""] + [f"- {c}" for c in q.context]
        lines += ["", f"**Question.** {q.text}", ""]
        if x.answer.recorded:
            lines.append(f"**Answer ({x.answer.member}).** {x.answer.text or '(no text)'}")
        else:
            lines.append("**Answer.** none recorded: no edit.")
        if x.outcomes:
            lines += ["", "Edits:", ""]
            for o in x.outcomes:
                if o.status == "applied":
                    lines.append(f"- applied (approved by {o.by}): {o.summary}")
                elif o.status == "declined":
                    lines.append(f"- declined by {o.by}: {o.summary}"
                                 + (f" ({o.reason})" if o.reason else ""))
                else:
                    lines.append(f"- invalid, not applied: {o.summary}: {o.reason}")
    return "\n".join(lines).rstrip() + "\n"


def changelog(run: RedTeamRun) -> str:
    """Return the readable changelog of a run (Markdown): every applied edit and why."""
    hyps = run.hypotheses
    first = hyps[0]
    stop = ("saturation: the last iteration added no edit" if hyps.saturated
            else "the iteration limit was reached")
    lines = [
        f"# Changelog of {first.name}",
        "",
        f"Red-teamed from {run.source} by hrrt redteam: {len(run.iterations)} iteration(s), "
        f"hypotheses {', '.join(hyps.names)}; stopped at {stop}.",
    ]
    for it in run.iterations:
        i = it.index
        if not it.n_applied:
            lines += ["", f"## Iteration {i}: no edit (saturation)", "",
                      f"{len(it.exchanges)} question(s) asked, none led to an edit; "
                      f"M{i - 1} is the final hypothesis."]
            continue
        lines += ["", f"## Iteration {i}: M{i - 1} -> M{i} ({it.n_applied} edit(s))", ""]
        new = it.result.history[len(it.model.history):]
        for h in new:
            lines += [f"- {h.summary}",
                      f"  - question: {h.question}",
                      f"  - behind it: {h.subject}",
                      f"  - answered by {h.member}, approved by {h.approved_by}"]
    return "\n".join(lines).rstrip() + "\n"


def write_run(run: RedTeamRun, directory: str | os.PathLike[str]) -> list[Path]:
    """Write the hypotheses, reports, changelog and session of ``run``; return the paths."""
    out = Path(directory)
    paths = run.hypotheses.save(out)
    for it in run.iterations:
        folder = out / f"iteration-{it.index}"
        folder.mkdir(parents=True, exist_ok=True)
        title = f"M{it.index - 1} ({it.model.name})"
        for name, text in (("hrrt2.md", hrrt2_report(it.model, it.level2, title)),
                           ("hrrt3.md", hrrt3_report(it.model, it.level3, title)),
                           ("hrrt4.md", hrrt4_report(it))):
            path = folder / name
            path.write_text(text, encoding="utf-8")
            paths.append(path)
    if any(it.snapshots for it in run.iterations):
        paths += write_level_snapshots(run, out / LEVELS_DIR)
    log = out / "changelog.md"
    log.write_text(changelog(run), encoding="utf-8")
    session = out / "session.yaml"
    run.session.save(session)
    return [*paths, log, session]


LEVELS_DIR = "levels"
LEVELS_INDEX = "levels.yaml"
LEVELS_FORMAT = "hrrt-level-snapshots/1"
_LEVEL_FILE = re.compile(r"^(M\d+-L[234]\.yaml|levels\.yaml)$")


def write_level_snapshots(run: RedTeamRun, directory: str | os.PathLike[str]) -> list[Path]:
    """Write the hypothesis after each level of each iteration (``M<i>-L<level>.yaml``).

    The index ``levels.yaml`` lists M0 (the run's input) and every snapshot with its
    iteration, level, edit count and sha256; :func:`load_level_snapshots` reads it back.
    """
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    paths: list[Path] = []
    entries: list[dict[str, Any]] = [{"name": "M0", "iteration": 0, "level": 0,
                                      "file": "../M0.yaml", "edits": 0}]
    base = len(run.hypotheses[0].history)
    for it in run.iterations:
        if not it.n_applied:
            continue
        for level, model in it.snapshots:
            name = f"M{it.index}-L{level}"
            header = (f"HRRT model hypothesis of {model.name} after level {level} of iteration "
                      f"{it.index}: M{it.index - 1} plus the approved edits of the answers to the "
                      f"questions of levels 2..{level}.\nWritten by hrrt redteam "
                      "--level-snapshots; see models/hrrt/README.md.")
            path = model.save(out / f"{name}.yaml", header)
            paths.append(path)
            entries.append({"name": name, "iteration": it.index, "level": level,
                            "file": path.name, "edits": len(model.history) - base,
                            "sha256": hashlib.sha256(path.read_bytes()).hexdigest()})
    index = out / LEVELS_INDEX
    index.write_text("# Hypotheses after each HRRT level of each iteration (hrrt redteam "
                     "--level-snapshots).\n" + dump_yaml({"format": LEVELS_FORMAT,
                                                          "model": run.hypotheses[0].name,
                                                          "members": entries}),
                     encoding="utf-8")
    return [*paths, index]


def load_level_snapshots(run_dir: str | os.PathLike[str]) -> list[dict[str, Any]]:
    """Return M0 and the level snapshots of a run directory, in order, with their models."""
    root = Path(run_dir) / LEVELS_DIR
    index = root / LEVELS_INDEX
    if not index.is_file():
        raise HypothesesError(f"{Path(run_dir)}: no {LEVELS_DIR}/{LEVELS_INDEX} (run hrrt "
                              "redteam with --level-snapshots)")
    data = load_yaml_text(index.read_text(encoding="utf-8"), str(index), HypothesesError)
    if not isinstance(data, dict) or data.get("format") != LEVELS_FORMAT:
        raise HypothesesError(f"{index}: format: expected {LEVELS_FORMAT!r}")
    out = []
    for entry in data.get("members") or []:
        path = root / entry["file"]
        if "sha256" in entry and hashlib.sha256(path.read_bytes()).hexdigest() != entry["sha256"]:
            raise HypothesesError(f"{index}: {path.name} changed since it was written")
        out.append({"name": entry["name"], "iteration": int(entry["iteration"]),
                    "level": str(entry["level"]), "edits": int(entry["edits"]),
                    "model": load_model(path)})
    return out


_OUTPUT_FILE = re.compile(r"^(M\d+\.(yaml|domain\.pddl|problem\.[a-z0-9_]+\.pddl)"
                          r"|hypotheses\.yaml|changelog\.md|session\.yaml)$")
_OUTPUT_DIR = re.compile(r"^iteration-\d+$")
_REPORTS = {"hrrt2.md", "hrrt3.md", "hrrt4.md"}


def clean_run_dir(directory: str | os.PathLike[str]) -> int:
    """Remove the files a previous run wrote into ``directory``; return how many.

    Only the names :func:`write_run` writes are removed (other files stay).
    """
    root = Path(directory)
    removed = 0
    if not root.is_dir():
        return 0
    for entry in sorted(root.iterdir()):
        if entry.is_file() and _OUTPUT_FILE.match(entry.name):
            entry.unlink()
            removed += 1
        elif entry.is_dir() and entry.name == LEVELS_DIR:
            for snap in sorted(entry.iterdir()):
                if snap.is_file() and _LEVEL_FILE.match(snap.name):
                    snap.unlink()
                    removed += 1
            if not any(entry.iterdir()):
                entry.rmdir()
        elif entry.is_dir() and _OUTPUT_DIR.match(entry.name):
            for report in sorted(entry.iterdir()):
                if report.is_file() and report.name in _REPORTS:
                    report.unlink()
                    removed += 1
            if not any(entry.iterdir()):
                entry.rmdir()
    return removed
