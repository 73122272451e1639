"""The blue team of HRRT level 4 and the approval of its edits.

A blue team answers the questions of the dialogue tree: :class:`PersonBlueTeam` (an
interactive terminal session, with injectable streams), :class:`ReplayBlueTeam` (a
recorded :class:`Session` file) or :class:`hrrt.llm.LlmBlueTeam` (an OpenAI-compatible
chat endpoint).  An :class:`Answer` carries free text and proposed edits; none of them
changes the model until an :class:`Approver` approves it: interactively
(:class:`InteractiveApproval`), or by a recorded policy for unattended runs
(:class:`ApproveAll`, :class:`ApproveKinds`, :class:`RecordedApproval` from a replayed
session).

A session file (YAML, ``format: hrrt-session/1``) records every question asked, the answer,
its member, the proposed edits and their approvals; replaying it reproduces the same
hypotheses byte for byte.
"""

from __future__ import annotations

import os
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping, Protocol, Sequence, TextIO

import yaml

from hrrt.dialogue import Question
from hrrt.edits import EDIT_KINDS, Edit, EditError, apply_edit, edit_from_dict
from hrrt.model import Model, dump_yaml, load_yaml_text

__all__ = [
    "Answer",
    "ApproveAll",
    "ApproveKinds",
    "Approver",
    "BlueTeam",
    "BlueTeamError",
    "Decision",
    "InteractiveApproval",
    "PersonBlueTeam",
    "ProposedEdit",
    "RecordedApproval",
    "ReplayBlueTeam",
    "SESSION_FORMAT",
    "Session",
    "SessionEdit",
    "SessionEntry",
    "screen_edits",
]

SESSION_FORMAT = "hrrt-session/1"


class BlueTeamError(ValueError):
    """Raise when a blue-team adapter cannot answer (bad session file, input ended, ...)."""


@dataclass(frozen=True)
class ProposedEdit:
    """An edit a blue-team member proposes, with its recorded approval when replayed."""

    data: Mapping[str, Any]
    recorded: bool | None = None
    recorded_by: str = ""


@dataclass(frozen=True)
class Answer:
    """A blue-team answer: who, free text, proposed edits and edits the adapter rejected."""

    member: str
    text: str
    edits: tuple[ProposedEdit, ...] = ()
    rejected: tuple[tuple[Any, str], ...] = ()
    recorded: bool = True


class BlueTeam(Protocol):
    """Answer questions of the dialogue tree (the blue team of HRRT level 4)."""

    def answer(self, question: Question, model: Model, iteration: int) -> Answer:
        """Return the answer to ``question`` about the current working ``model``."""
        ...


@dataclass(frozen=True)
class Decision:
    """The approval decision on one proposed edit and who made it."""

    approved: bool
    by: str
    note: str = ""


class Approver(Protocol):
    """Approve or decline a proposed edit before it changes the model."""

    def decide(self, question: Question, edit: Edit, proposed: ProposedEdit,
               member: str) -> Decision:
        """Return the decision on ``edit`` proposed by ``member`` for ``question``."""
        ...


def screen_edits(model: Model, raw_edits: Sequence[Any], origin: str
                 ) -> tuple[list[Mapping[str, Any]], list[tuple[Any, str]]]:
    """Split raw edits into those that apply in turn to ``model`` and the rejected ones.

    Each valid edit is applied to a working copy so that later edits may build on earlier
    ones (e.g. add a state, then an action that uses it).  Rejected edits come with the
    validation error.
    """
    working = model
    valid: list[Mapping[str, Any]] = []
    rejected: list[tuple[Any, str]] = []
    for i, raw in enumerate(raw_edits):
        try:
            edit = edit_from_dict(raw, f"{origin} edit {i + 1}")
            working = apply_edit(working, edit)
        except EditError as exc:
            rejected.append((raw, str(exc)))
            continue
        valid.append(edit.to_dict())
    return valid, rejected


# -- approvals ----------------------------------------------------------------------------------
class ApproveAll:
    """Approve every proposed edit (an unattended run's recorded policy)."""

    def __init__(self, by: str = "policy:approve-all") -> None:
        """Name the policy in the provenance of approved edits as ``by``."""
        self.by = by

    def decide(self, question: Question, edit: Edit, proposed: ProposedEdit,
               member: str) -> Decision:
        """Approve the edit."""
        return Decision(True, self.by)


class ApproveKinds:
    """Approve the edits of the listed kinds and decline the others."""

    def __init__(self, kinds: Sequence[str], by: str | None = None) -> None:
        """Approve edits whose kind is in ``kinds`` (each one of the edit kinds)."""
        unknown = sorted(set(kinds) - set(EDIT_KINDS))
        if unknown or not kinds:
            raise BlueTeamError(f"approve kinds: unknown or no edit kind(s) "
                                f"{', '.join(unknown) or '(none given)'} "
                                f"(known: {', '.join(EDIT_KINDS)})")
        self.kinds = tuple(kinds)
        self.by = by or f"policy:approve-kinds:{','.join(self.kinds)}"

    def decide(self, question: Question, edit: Edit, proposed: ProposedEdit,
               member: str) -> Decision:
        """Approve the edit if its kind is listed."""
        if edit.kind in self.kinds:
            return Decision(True, self.by)
        return Decision(False, self.by, f"kind {edit.kind} is not approved by the policy")


class RecordedApproval:
    """Take the approval recorded with each replayed edit; decline edits without one."""

    def decide(self, question: Question, edit: Edit, proposed: ProposedEdit,
               member: str) -> Decision:
        """Return the recorded decision."""
        if proposed.recorded is None:
            return Decision(False, "recorded", "no recorded approval")
        return Decision(proposed.recorded, proposed.recorded_by or "recorded")


class InteractiveApproval:
    """Ask a person at the terminal to approve each edit."""

    def __init__(self, input: TextIO | None = None, output: TextIO | None = None,
                 approver: str = "person") -> None:
        """Read answers from ``input`` and write prompts to ``output`` (stdin/stderr)."""
        self.input = input or sys.stdin
        self.output = output or sys.stderr
        self.approver = approver

    def decide(self, question: Question, edit: Edit, proposed: ProposedEdit,
               member: str) -> Decision:
        """Show the edit and ask ``Apply? [y/n]`` until the answer is y or n."""
        out = self.output
        print(f"Proposed by {member}: {edit.summary()}", file=out)
        print(f"  {_one_line(edit.to_dict())}", file=out)
        while True:
            print("Apply this edit? [y/n] ", end="", file=out, flush=True)
            line = self.input.readline()
            if not line:
                print("", file=out, flush=True)
                raise BlueTeamError("interactive approval: input ended before a decision")
            reply = line.strip().lower()
            if reply in ("y", "yes"):
                return Decision(True, self.approver)
            if reply in ("n", "no"):
                return Decision(False, self.approver, "declined")
            print("Please answer y or n.", file=out)


def _one_line(data: Any) -> str:
    return yaml.safe_dump(data, default_flow_style=True, sort_keys=False, width=10_000).strip()


# -- sessions -----------------------------------------------------------------------------------
@dataclass
class SessionEdit:
    """A proposed edit of a session and its approval (``approved`` None: not decided)."""

    edit: Any
    approved: bool | None = None
    by: str = ""
    note: str = ""

    def to_dict(self) -> dict[str, Any]:
        """Return the entry as a plain mapping."""
        out: dict[str, Any] = {"edit": self.edit}
        if self.approved is not None:
            out["approved"] = self.approved
        if self.by:
            out["by"] = self.by
        if self.note:
            out["note"] = self.note
        return out


@dataclass
class SessionEntry:
    """One answered question of a session."""

    question: str
    member: str
    answer: str
    edits: list[SessionEdit] = field(default_factory=list)
    iteration: int | None = None
    asked: str = ""

    def to_dict(self) -> dict[str, Any]:
        """Return the entry as a plain mapping."""
        out: dict[str, Any] = {"question": self.question}
        if self.iteration is not None:
            out["iteration"] = self.iteration
        if self.asked:
            out["asked"] = self.asked
        out["member"] = self.member
        out["answer"] = self.answer
        if self.edits:
            out["edits"] = [e.to_dict() for e in self.edits]
        return out


class Session:
    """A recorded blue-team session: answers by question id, in the order they were given."""

    def __init__(self, model: str = "", entries: Sequence[SessionEntry] = (),
                 header: str = "", origin: str = "<session>",
                 autosave: str | os.PathLike[str] | None = None) -> None:
        """Hold ``entries`` recorded for the model called ``model``.

        With ``autosave`` the session is written to that file after every :meth:`add`, so
        the answers given so far survive a run that fails or is interrupted.
        """
        self.model = model
        self.entries = list(entries)
        self.header = header
        self.origin = origin
        self.autosave = Path(autosave) if autosave is not None else None

    def find(self, question_id: str) -> SessionEntry | None:
        """Return the entry answering ``question_id``, or None."""
        return next((e for e in self.entries if e.question == question_id), None)

    def add(self, entry: SessionEntry) -> None:
        """Append ``entry``; raise BlueTeamError if its question is already answered."""
        if self.find(entry.question) is not None:
            raise BlueTeamError(f"{self.origin}: question {entry.question!r} answered twice")
        self.entries.append(entry)
        if self.autosave is not None:
            self.save(self.autosave)

    def to_dict(self) -> dict[str, Any]:
        """Return the session as a plain mapping."""
        return {"format": SESSION_FORMAT, "model": self.model,
                "answers": [e.to_dict() for e in self.entries]}

    def to_yaml(self) -> str:
        """Return the session as deterministic YAML, the header as # comment lines."""
        head = "".join(f"# {line}".rstrip() + "\n" for line in self.header.splitlines())
        return head + dump_yaml(self.to_dict())

    def save(self, path: str | os.PathLike[str]) -> Path:
        """Write the session to ``path`` (parents created); return the path.

        The text goes to a temporary file first, which then replaces ``path``: a reader never
        sees half a session.
        """
        target = Path(path)
        target.parent.mkdir(parents=True, exist_ok=True)
        partial = target.with_name(f".{target.name}.partial")
        partial.write_text(self.to_yaml(), encoding="utf-8")
        os.replace(partial, target)
        return target

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> "Session":
        """Load and validate a session file; raise BlueTeamError naming the file and field."""
        file = Path(path)
        label = str(file)
        if not file.is_file():
            raise BlueTeamError(f"{label}: no such session file")
        try:
            text = file.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise BlueTeamError(f"{label}: cannot read the file: {exc}") from exc
        header = "\n".join(line[2:] if line.startswith("# ") else line.lstrip("#")
                           for line in text.splitlines() if line.startswith("#"))
        session = cls.from_dict(load_yaml_text(text, label, BlueTeamError), label)
        session.header = header
        return session

    @classmethod
    def from_dict(cls, data: Any, origin: str = "<session>") -> "Session":
        """Validate a session mapping and build the session."""
        def fail(where: str, message: str) -> BlueTeamError:
            return BlueTeamError(f"{origin}: {where}: {message}")

        if not isinstance(data, Mapping):
            raise fail("top level", f"expected a mapping, got {type(data).__name__}")
        extra = sorted(str(k) for k in data if k not in ("format", "model", "answers"))
        if extra:
            raise fail("top level", f"unexpected key(s) {', '.join(extra)}")
        if data.get("format") != SESSION_FORMAT:
            raise fail("format", f"expected {SESSION_FORMAT!r}, got {data.get('format')!r}")
        model = data.get("model", "")
        if not isinstance(model, str):
            raise fail("model", f"expected a model name, got {model!r}")
        answers = data.get("answers") or []
        if not isinstance(answers, list):
            raise fail("answers", "expected a list of answers")
        session = cls(model, origin=origin)
        entry_keys = ("question", "iteration", "asked", "member", "answer", "edits")
        for i, raw in enumerate(answers):
            where = f"answers[{i}]"
            if not isinstance(raw, Mapping):
                raise fail(where, "expected a mapping")
            extra = sorted(str(k) for k in raw if k not in entry_keys)
            if extra:
                raise fail(where, f"unexpected key(s) {', '.join(extra)} "
                                  f"(allowed: {', '.join(entry_keys)})")
            question = raw.get("question")
            if not isinstance(question, str) or not question:
                raise fail(f"{where}.question", f"expected a question id, got {question!r}")
            member = raw.get("member")
            if not isinstance(member, str) or not member.strip():
                raise fail(f"{where}.member", f"expected the blue-team member, got {member!r}")
            answer = raw.get("answer", "")
            if not isinstance(answer, str):
                raise fail(f"{where}.answer", f"expected text, got {answer!r}")
            iteration = raw.get("iteration")
            if iteration is not None and (isinstance(iteration, bool)
                                          or not isinstance(iteration, int)):
                raise fail(f"{where}.iteration", f"expected an integer, got {iteration!r}")
            edits = []
            raw_edits = raw.get("edits") or []
            if not isinstance(raw_edits, list):
                raise fail(f"{where}.edits", "expected a list")
            for j, e in enumerate(raw_edits):
                here = f"{where}.edits[{j}]"
                if not isinstance(e, Mapping) or "edit" not in e:
                    raise fail(here, "expected a mapping with an 'edit' key")
                extra = sorted(str(k) for k in e if k not in ("edit", "approved", "by", "note"))
                if extra:
                    raise fail(here, f"unexpected key(s) {', '.join(extra)}")
                approved = e.get("approved")
                if approved is not None and not isinstance(approved, bool):
                    raise fail(f"{here}.approved", f"expected true or false, got {approved!r}")
                edits.append(SessionEdit(e["edit"], approved, str(e.get("by") or ""),
                                         " ".join(str(e.get("note") or "").split())))
            entry = SessionEntry(question, " ".join(member.split()), " ".join(answer.split()),
                                 edits, iteration,
                                 " ".join(str(raw.get("asked") or "").split()))
            if session.find(question) is not None:
                raise fail(f"{where}.question", f"question {question!r} is answered twice")
            session.entries.append(entry)
        return session


# -- adapters -----------------------------------------------------------------------------------
class ReplayBlueTeam:
    """Answer from a recorded session; a question without a recorded answer gets none."""

    def __init__(self, session: Session) -> None:
        """Replay ``session`` (see :meth:`Session.load`)."""
        self.session = session
        self.used: list[str] = []
        self.unanswered: list[str] = []

    @classmethod
    def from_file(cls, path: str | os.PathLike[str]) -> "ReplayBlueTeam":
        """Load the session file at ``path`` and replay it."""
        return cls(Session.load(path))

    def answer(self, question: Question, model: Model, iteration: int) -> Answer:
        """Return the recorded answer to ``question`` (with its recorded approvals)."""
        entry = self.session.find(question.id)
        if entry is None:
            self.unanswered.append(question.id)
            return Answer("replay", "", recorded=False)
        self.used.append(question.id)
        edits = tuple(ProposedEdit(e.edit, e.approved, e.by) for e in entry.edits)
        return Answer(entry.member, entry.answer, edits)

    def unused(self) -> list[str]:
        """Return the recorded questions that were never asked."""
        return [e.question for e in self.session.entries if e.question not in self.used]


class PersonBlueTeam:
    """Ask a person at a terminal: show the question and its context, read the answer."""

    def __init__(self, input: TextIO | None = None, output: TextIO | None = None,
                 member: str = "person") -> None:
        """Read from ``input`` and write to ``output`` (stdin and stderr by default)."""
        self.input = input or sys.stdin
        self.output = output or sys.stderr
        self.member = member
        self.count = 0

    def _read(self, prompt: str) -> str:
        print(prompt, end="", file=self.output, flush=True)
        line = self.input.readline()
        if not line:
            print("", file=self.output, flush=True)
            raise BlueTeamError("person blue team: input ended before the answer")
        return line.rstrip("\n")

    def answer(self, question: Question, model: Model, iteration: int) -> Answer:
        """Show ``question``, read a one-line answer and the proposed edits."""
        self.count += 1
        out = self.output
        print("", file=out)
        print(f"== Question {self.count} (iteration {iteration}) [{question.id}]", file=out)
        if question.context:
            print("Context:", file=out)
            for line in question.context:
                print(f"  {line}", file=out)
        print(f"Question: {question.text}", file=out)
        if question.proposals:
            print("Proposed edits:", file=out)
            for k, p in enumerate(question.proposals, start=1):
                print(f"  [{k}] {_one_line(p)}", file=out)
        text = self._read("Answer (one line, empty for none): ").strip()
        print("Edits: a proposal number, or an edit as a one-line YAML mapping "
              "(e.g. {kind: add_knowledge, text: ..., source: ...}); an empty line ends.",
              file=out)
        working = model
        edits: list[ProposedEdit] = []
        while True:
            line = self._read("edit> ").strip()
            if not line:
                break
            if line.isdigit():
                k = int(line)
                if not 1 <= k <= len(question.proposals):
                    print(f"  no proposal {k}", file=out)
                    continue
                raw: Any = dict(question.proposals[k - 1])
            else:
                try:
                    raw = load_yaml_text(line, "edit", EditError)
                except EditError as exc:
                    print(f"  not YAML: {exc}", file=out)
                    continue
            try:
                edit = edit_from_dict(raw, "edit")
                working = apply_edit(working, edit)
            except EditError as exc:
                print(f"  rejected: {exc}", file=out)
                continue
            print(f"  ok: {edit.summary()}", file=out)
            edits.append(ProposedEdit(edit.to_dict()))
        return Answer(self.member, text, tuple(edits))
