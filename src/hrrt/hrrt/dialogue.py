"""The dialogue tree of HRRT level 4: probing questions prompted by what levels 2 and 3 found.

A dialogue tree (YAML, ``format: hrrt-dialogue/1``) is data: a list of root questions,
each with a ``trigger`` (a finding kind of :data:`hrrt.levels.FINDING_KINDS`, or
``always`` for a general question asked once per run), an optional ``applies_if`` filter
on the model, a ``text`` template, optional ``proposals`` (edit templates offered to the
blue team) and ``follow_ups``: child questions asked right after their parent when its
answer led to an edit (``when: edited``), did not (``when: not_edited``), or ``always``.

Templates use ``{field}`` placeholders filled from the finding (see :data:`TRIGGER_FIELDS`)
and the model (``model``, ``robot``, ``domain``).  In a proposal, a string that is exactly
one placeholder keeps the field's type (e.g. a boolean); a proposal that needs a field the
finding lacks is left out.

The general tree and the domain trees ship as package data (``hrrt/dialogue/*.yaml``);
:func:`trees_for` picks the general tree plus the tree of the model's ``domain``.
"""

from __future__ import annotations

import os
import re
import string
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from hrrt.levels import Finding
from hrrt.model import ACTION_KINDS, AGENTS, Model, load_yaml_text

__all__ = [
    "DialogueError",
    "DialogueNode",
    "DialogueTree",
    "FORMAT",
    "Question",
    "TRIGGER_FIELDS",
    "follow_ups",
    "list_trees",
    "load_tree",
    "root_questions",
    "trees_for",
]

FORMAT = "hrrt-dialogue/1"
_MODEL_FIELDS = ("model", "robot", "domain")
#: The fields every finding of a trigger kind provides to question templates.
TRIGGER_FIELDS: dict[str, tuple[str, ...]] = {
    "always": (),
    "unsafe_initial_state": ("initial", "unsafe"),
    "enters_unsafe": ("unsafe", "category", "unsafe_when", "actions", "count", "example",
                      "action"),
    "must_enter_unsafe": ("action", "unsafe", "post"),
    "never_applies": ("action", "agent", "pre"),
    "unsatisfied_precondition": ("action", "agent", "literal", "var", "value", "pre"),
    "unused_postcondition": ("action", "agent", "literal", "var", "value"),
    "unchecked_safety_change": ("action", "agent", "var", "value", "literal", "unsafe",
                                "category", "unsafe_when", "others", "what"),
}
_WHEN = ("always", "edited", "not_edited")
_ID_RE = re.compile(r"^[a-z][a-z0-9_]*$")


class DialogueError(ValueError):
    """Raise when a dialogue tree file is missing or invalid."""


@dataclass(frozen=True)
class DialogueNode:
    """A question template of a dialogue tree, with its follow-up questions."""

    id: str
    trigger: str
    text: str
    proposals: tuple[Mapping[str, Any], ...] = ()
    applies_if: Mapping[str, Any] | None = None
    when: str = "always"
    follow_ups: tuple["DialogueNode", ...] = ()


@dataclass(frozen=True)
class DialogueTree:
    """A dialogue tree: general (no domain) or for one domain."""

    name: str
    domain: str
    description: str
    nodes: tuple[DialogueNode, ...]
    origin: str = ""


@dataclass(frozen=True)
class Question:
    """A question put to the blue team: rendered text, context and proposed edits."""

    id: str
    node: str
    tree: str
    text: str
    context: tuple[str, ...]
    proposals: tuple[Mapping[str, Any], ...]
    finding: Finding | None
    depth: int = 0

    @property
    def subject(self) -> str:
        """Return what the question is about: the finding it came from, or ``general``."""
        return self.finding.id if self.finding else "general"


# -- loading ------------------------------------------------------------------------------------
def _dir() -> Any:
    return resources.files("hrrt").joinpath("dialogue")


def list_trees() -> list[str]:
    """Return the names of the dialogue trees shipped with the package, sorted."""
    return sorted(e.name[:-len(".yaml")] for e in _dir().iterdir() if e.name.endswith(".yaml"))


def load_tree(name_or_path: str | os.PathLike[str]) -> DialogueTree:
    """Load and validate a shipped dialogue tree by name, or a tree file by path."""
    text_name = os.fspath(name_or_path)
    if isinstance(name_or_path, str) and text_name in list_trees():
        label = f"dialogue/{text_name}.yaml (package data)"
        text = _dir().joinpath(f"{text_name}.yaml").read_text(encoding="utf-8")
    else:
        path = Path(text_name)
        if not path.is_file():
            raise DialogueError(f"unknown dialogue tree {text_name!r}: not a shipped tree "
                                f"({', '.join(list_trees())}) and no such file")
        label = str(path)
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            raise DialogueError(f"{label}: cannot read the file: {exc}") from exc
    return tree_from_dict(load_yaml_text(text, label, DialogueError), label)


def _fail(origin: str, where: str, message: str) -> DialogueError:
    return DialogueError(f"{origin}: {where}: {message}")


def _placeholders(template: Any) -> set[str]:
    found: set[str] = set()
    if isinstance(template, str):
        try:
            parsed = list(string.Formatter().parse(template))
        except ValueError as exc:
            raise DialogueError(f"bad template {template!r}: {exc}") from exc
        for _, name, _, _ in parsed:
            if name == "":
                raise DialogueError(f"bad template {template!r}: '{{}}' needs a field name")
            if name:
                found.add(name)
    elif isinstance(template, Mapping):
        for k, v in template.items():
            found |= _placeholders(k) | _placeholders(v)
    elif isinstance(template, list):
        for v in template:
            found |= _placeholders(v)
    return found


def _node(raw: Any, origin: str, where: str, trigger: str | None, seen: set[str]) -> DialogueNode:
    if not isinstance(raw, Mapping):
        raise _fail(origin, where, f"expected a mapping, got {type(raw).__name__}")
    allowed = ("id", "text", "proposals", "applies_if", "follow_ups") + (
        ("trigger",) if trigger is None else ("when",))
    extra = sorted(str(k) for k in raw if k not in allowed)
    if extra:
        raise _fail(origin, where, f"unexpected key(s) {', '.join(extra)} "
                                   f"(allowed: {', '.join(allowed)})")
    for key in ("id", "text") + (("trigger",) if trigger is None else ()):
        if key not in raw:
            raise _fail(origin, where, f"missing key {key}")
    node_id = raw["id"]
    if not isinstance(node_id, str) or not _ID_RE.match(node_id):
        raise _fail(origin, f"{where}.id", f"expected a lower_snake_case id, got {node_id!r}")
    if node_id in seen:
        raise _fail(origin, f"{where}.id", f"duplicate question id {node_id!r}")
    seen.add(node_id)
    where = f"{where} ({node_id})"
    own_trigger = raw.get("trigger", trigger)
    if own_trigger not in TRIGGER_FIELDS:
        raise _fail(origin, f"{where}.trigger",
                    f"expected one of {', '.join(TRIGGER_FIELDS)}, got {own_trigger!r}")
    text = raw["text"]
    if not isinstance(text, str) or not text.strip():
        raise _fail(origin, f"{where}.text", f"expected a non-empty string, got {text!r}")
    known = set(TRIGGER_FIELDS[own_trigger]) | set(_MODEL_FIELDS)
    try:
        unknown = sorted(_placeholders(text) - known)
        for proposal in raw.get("proposals") or []:
            _placeholders(proposal)
    except DialogueError as exc:
        raise _fail(origin, f"{where}", str(exc)) from exc
    if unknown:
        raise _fail(origin, f"{where}.text",
                    f"unknown placeholder(s) {', '.join(unknown)} for trigger {own_trigger} "
                    f"(known: {', '.join(sorted(known))})")
    proposals = raw.get("proposals") or []
    if not isinstance(proposals, list) or not all(isinstance(p, Mapping) for p in proposals):
        raise _fail(origin, f"{where}.proposals", "expected a list of edit mappings")
    for j, p in enumerate(proposals):
        if "kind" not in p:
            raise _fail(origin, f"{where}.proposals[{j}]", "missing key kind")
    applies_if = raw.get("applies_if")
    if applies_if is not None:
        if not isinstance(applies_if, Mapping):
            raise _fail(origin, f"{where}.applies_if", "expected a mapping")
        for key, value in applies_if.items():
            if key not in ("agents", "kinds", "states", "domain"):
                raise _fail(origin, f"{where}.applies_if",
                            f"unknown key {key!r} (allowed: agents, kinds, states, domain)")
            if key in ("agents", "kinds", "states") and not (
                    isinstance(value, list) and all(isinstance(v, str) for v in value)):
                raise _fail(origin, f"{where}.applies_if.{key}", "expected a list of names")
            if key == "agents" and set(value) - set(AGENTS):
                raise _fail(origin, f"{where}.applies_if.agents",
                            f"agents are {', '.join(AGENTS)}, got {value!r}")
            if key == "kinds" and set(value) - set(ACTION_KINDS):
                raise _fail(origin, f"{where}.applies_if.kinds",
                            f"kinds are {', '.join(ACTION_KINDS)}, got {value!r}")
    when = raw.get("when", "always")
    if when not in _WHEN:
        raise _fail(origin, f"{where}.when", f"expected one of {', '.join(_WHEN)}, got {when!r}")
    children_raw = raw.get("follow_ups") or []
    if not isinstance(children_raw, list):
        raise _fail(origin, f"{where}.follow_ups", "expected a list of questions")
    children = tuple(_node(c, origin, f"{where}.follow_ups[{k}]", own_trigger, seen)
                     for k, c in enumerate(children_raw))
    return DialogueNode(node_id, own_trigger, " ".join(text.split()),
                        tuple(dict(p) for p in proposals), applies_if, when, children)


def tree_from_dict(data: Any, origin: str = "<dialogue>") -> DialogueTree:
    """Validate a dialogue-tree mapping and build the tree; raise DialogueError."""
    if not isinstance(data, Mapping):
        raise _fail(origin, "top level", f"expected a mapping, got {type(data).__name__}")
    allowed = ("format", "name", "domain", "description", "questions")
    extra = sorted(str(k) for k in data if k not in allowed)
    if extra:
        raise _fail(origin, "top level", f"unexpected key(s) {', '.join(extra)}")
    if data.get("format") != FORMAT:
        raise _fail(origin, "format", f"expected {FORMAT!r}, got {data.get('format')!r}")
    name = data.get("name")
    if not isinstance(name, str) or not _ID_RE.match(name):
        raise _fail(origin, "name", f"expected a lower_snake_case name, got {name!r}")
    domain = data.get("domain") or ""
    if not isinstance(domain, str):
        raise _fail(origin, "domain", f"expected a domain name, got {domain!r}")
    questions = data.get("questions")
    if not isinstance(questions, list) or not questions:
        raise _fail(origin, "questions", "expected a non-empty list of questions")
    seen: set[str] = set()
    nodes = tuple(_node(q, origin, f"questions[{i}]", None, seen)
                  for i, q in enumerate(questions))
    description = " ".join(str(data.get("description") or "").split())
    return DialogueTree(name, domain, description, nodes, origin)


def trees_for(model: Model, extra: Sequence[str | os.PathLike[str]] = ()) -> list[DialogueTree]:
    """Return the general tree, the shipped tree of the model's domain, then ``extra`` trees.

    Question ids must be unique over all the trees; raise DialogueError if they are not.
    """
    trees = [load_tree("general")]
    if model.domain:
        trees += [t for t in (load_tree(n) for n in list_trees() if n != "general")
                  if t.domain == model.domain]
    trees += [load_tree(p) for p in extra]
    seen: dict[str, str] = {}
    for tree in trees:
        for node in _walk(tree.nodes):
            if node.id in seen:
                raise DialogueError(f"{tree.origin}: question id {node.id!r} is also in "
                                    f"{seen[node.id]}")
            seen[node.id] = tree.origin
    return trees


def _walk(nodes: Iterable[DialogueNode]) -> Iterable[DialogueNode]:
    for node in nodes:
        yield node
        yield from _walk(node.follow_ups)


# -- instantiation ----------------------------------------------------------------------------
def applies(node: DialogueNode, model: Model) -> bool:
    """Return whether the node's ``applies_if`` filter admits ``model``."""
    cond = node.applies_if or {}
    if "agents" in cond and not {a.agent for a in model.actions} & set(cond["agents"]):
        return False
    if "kinds" in cond and not {a.kind for a in model.actions} & set(cond["kinds"]):
        return False
    if "states" in cond and not set(cond["states"]) <= set(model.variables):
        return False
    if "domain" in cond and model.domain != cond["domain"]:
        return False
    return True


class _Missing(KeyError):
    pass


def _render(template: Any, fields: Mapping[str, Any]) -> Any:
    if isinstance(template, str):
        names = [n for _, n, _, _ in string.Formatter().parse(template) if n]
        for n in names:
            if n not in fields or fields[n] in ("", None):
                raise _Missing(n)
        if len(names) == 1 and template == "{" + names[0] + "}":
            return fields[names[0]]
        return template.format(**{n: fields[n] for n in names})
    if isinstance(template, Mapping):
        return {str(_render(k, fields)): _render(v, fields) for k, v in template.items()}
    if isinstance(template, list):
        return [_render(v, fields) for v in template]
    return template


def _fields(model: Model, finding: Finding | None) -> dict[str, Any]:
    fields: dict[str, Any] = {"model": model.name, "robot": model.robot or "the robot",
                              "domain": model.domain or "general"}
    if finding is not None:
        fields.update(finding.fields)
    return fields


def _question(node: DialogueNode, tree: DialogueTree, model: Model, finding: Finding | None,
              qid: str, depth: int) -> Question:
    fields = _fields(model, finding)
    text = node.text.format(**{k: fields.get(k, "") for k in _placeholders(node.text)})
    proposals = []
    for template in node.proposals:
        try:
            proposals.append(_render(template, fields))
        except _Missing:
            continue
    context: tuple[str, ...] = ()
    if finding is not None:
        context = (f"HRRT{finding.level} {finding.kind}: {finding.summary}",) + finding.context
    return Question(qid, node.id, tree.name, text, context, tuple(proposals), finding, depth)


def root_questions(trees: Sequence[DialogueTree], model: Model, found: Sequence[Finding],
                   asked: Iterable[str] = ()) -> list[tuple[DialogueNode, DialogueTree, Question]]:
    """Return the root questions prompted by ``found``, skipping the ids in ``asked``.

    Trees, nodes and findings are taken in order; a general (``always``) question has the
    node id as its id, a triggered one ``node:finding-subject``.
    """
    done = set(asked)
    out = []
    for tree in trees:
        for node in tree.nodes:
            if not applies(node, model):
                continue
            if node.trigger == "always":
                if node.id not in done:
                    done.add(node.id)
                    out.append((node, tree, _question(node, tree, model, None, node.id, 0)))
                continue
            for finding in found:
                if finding.kind != node.trigger:
                    continue
                qid = f"{node.id}:{finding.subject}"
                if qid in done:
                    continue
                done.add(qid)
                out.append((node, tree, _question(node, tree, model, finding, qid, 0)))
    return out


def follow_ups(node: DialogueNode, tree: DialogueTree, parent: Question, model: Model,
               edited: bool, asked: Iterable[str] = ()) -> list[tuple[DialogueNode, Question]]:
    """Return the follow-up questions of ``parent`` given whether its answer edited the model."""
    done = set(asked)
    out = []
    for child in node.follow_ups:
        if child.when == "edited" and not edited or child.when == "not_edited" and edited:
            continue
        if not applies(child, model):
            continue
        qid = f"{parent.id}/{child.id}"
        if qid in done:
            continue
        out.append((child, _question(child, tree, model, parent.finding, qid,
                                     parent.depth + 1)))
    return out

