"""Structured model edits: what a blue-team answer turns into, and how it changes a model.

An edit is a mapping with a ``kind`` and the fields of that kind (see :data:`EDIT_KINDS`
and models/hrrt/README.md):

==========================  ==========================================================
``add_state``               a fact, or a group of values (``values``); ``initial`` value
``modify_state``            a state's ``doc``, a group's ``add_values``, its ``initial``
``add_action``              an ``action`` mapping, as in a model file
``modify_action``           ``pre``/``remove_pre``, ``add``/``delete``/``set``,
                            ``remove_effects``, ``doc``, ``agent``, ``kind``
``mark_unsafe``             an unsafe condition ``when`` (``category`` safety or task)
``add_validation_action``   a check ``action``; the actions it comes ``before`` require
                            (and, with ``consume``, use up) the facts it adds
``add_contingency``         an ``action`` with the ``trigger`` it answers
``add_hazard``              a hazard (likelihood, consequence, consequence states)
``add_mitigation``          a mitigating action with its ``autonomy`` (``for_hazards``)
``add_knowledge``           free ``text`` with its ``source``
==========================  ==========================================================

:func:`apply_edit` returns a new, fully re-validated model; an edit that names an
unknown element or leaves the model invalid raises :class:`EditError` (a ValueError).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Any, Mapping

from hrrt.model import HistoryEntry, Model, ModelError, format_condition, model_from_dict

__all__ = ["EDIT_KINDS", "Edit", "EditError", "apply_edit", "edit_from_dict"]

#: Every edit kind with its (required keys, optional keys), in canonical key order.
EDIT_KINDS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "add_state": (("name",), ("type", "values", "doc", "initial")),
    "modify_state": (("name",), ("doc", "add_values", "initial")),
    "add_action": (("action",), ()),
    "modify_action": (("name",), ("doc", "agent", "kind", "pre", "remove_pre", "add", "delete",
                                  "set", "remove_effects")),
    "mark_unsafe": (("name", "when"), ("category", "doc")),
    "add_validation_action": (("action",), ("before", "consume")),
    "add_contingency": (("action",), ()),
    "add_hazard": (("name", "likelihood", "consequence", "consequence_states"),
                   ("label", "condition", "mitigation")),
    "add_mitigation": (("name", "autonomy"), ("doc", "for_hazards")),
    "add_knowledge": (("text", "source"), ()),
}


class EditError(ValueError):
    """Raise when an edit is malformed or would leave the model invalid."""


@dataclass(frozen=True)
class Edit:
    """A validated-shape model edit; apply it with :func:`apply_edit`."""

    kind: str
    data: Mapping[str, Any]

    @property
    def target(self) -> str:
        """Return the name of the element the edit adds or changes."""
        if "action" in self.data:
            return str(self.data["action"].get("name", "?"))
        if self.kind == "add_knowledge":
            return "knowledge"
        return str(self.data.get("name", "?"))

    def to_dict(self) -> dict[str, Any]:
        """Return the edit as a plain mapping, ``kind`` first and keys in canonical order."""
        required, optional = EDIT_KINDS[self.kind]
        out: dict[str, Any] = {"kind": self.kind}
        for key in required + optional:
            if key in self.data:
                out[key] = copy.deepcopy(self.data[key])
        return out

    def summary(self) -> str:
        """Return a one-line description of the edit."""
        d = self.data
        if self.kind == "add_state":
            values = d.get("values")
            if values or d.get("type") == "group":
                return f"add group {d['name']} ({', '.join(map(str, values or []))})"
            return f"add fact {d['name']}"
        if self.kind == "modify_state":
            parts = []
            if d.get("add_values"):
                parts.append(f"add values {', '.join(map(str, d['add_values']))}")
            if "initial" in d:
                parts.append(f"initially {d['initial']}")
            if "doc" in d:
                parts.append("doc")
            return f"modify state {d['name']}: {'; '.join(parts) or 'no change'}"
        if self.kind in ("add_action", "add_validation_action", "add_contingency"):
            a = d["action"]
            what = {"add_action": "action", "add_validation_action": "validation action",
                    "add_contingency": "contingency"}[self.kind]
            text = f"add {what} {a.get('name', '?')}"
            if self.kind == "add_contingency" and a.get("trigger"):
                text += f" for {a['trigger']}"
            if self.kind == "add_validation_action" and d.get("before"):
                text += f" before {', '.join(map(str, d['before']))}"
            return text
        if self.kind == "modify_action":
            parts = []
            if d.get("pre"):
                parts.append(f"pre {_cond(d['pre'])}")
            if d.get("remove_pre"):
                parts.append(f"drop pre {', '.join(map(str, d['remove_pre']))}")
            if d.get("add"):
                parts.append(f"add {', '.join(map(str, d['add']))}")
            if d.get("delete"):
                parts.append(f"delete {', '.join(map(str, d['delete']))}")
            if d.get("set"):
                parts.append(f"set {_cond(d['set'])}")
            if d.get("remove_effects"):
                parts.append(f"drop effects on {', '.join(map(str, d['remove_effects']))}")
            for key in ("agent", "kind"):
                if key in d:
                    parts.append(f"{key} {d[key]}")
            if "doc" in d:
                parts.append("doc")
            return f"modify action {d['name']}: {'; '.join(parts) or 'no change'}"
        if self.kind == "mark_unsafe":
            return (f"mark unsafe {d['name']} ({d.get('category', 'safety')}): "
                    f"{_cond(d['when'])}")
        if self.kind == "add_hazard":
            return (f"add hazard {d['name']} (L{d['likelihood']} C{d['consequence']}: "
                    f"{', '.join(map(str, d['consequence_states']))})")
        if self.kind == "add_mitigation":
            text = f"add mitigation {d['name']} (autonomy {d['autonomy']})"
            if d.get("for_hazards"):
                text += f" for {', '.join(map(str, d['for_hazards']))}"
            return text
        text = " ".join(str(d["text"]).split())
        return f"add knowledge: {text[:60]}{'...' if len(text) > 60 else ''}"


def _cond(raw: Any) -> str:
    if isinstance(raw, Mapping):
        try:
            return format_condition({str(k): v for k, v in raw.items()})
        except (TypeError, ValueError):
            pass
    return str(raw)


def edit_from_dict(data: Any, origin: str = "<edit>") -> Edit:
    """Check the shape of an edit mapping (kind, keys, field types) and return the Edit.

    Whether the edit fits a model is checked by :func:`apply_edit`.  Raise EditError
    naming ``origin`` and the field at fault.
    """
    if not isinstance(data, Mapping):
        raise EditError(f"{origin}: expected an edit mapping, got {type(data).__name__}")
    kind = data.get("kind")
    if kind not in EDIT_KINDS:
        raise EditError(f"{origin}: kind: expected one of {', '.join(EDIT_KINDS)}, got {kind!r}")
    required, optional = EDIT_KINDS[kind]
    missing = [k for k in required if k not in data]
    if missing:
        raise EditError(f"{origin}: {kind}: missing key(s) {', '.join(missing)}")
    extra = sorted(str(k) for k in data if k != "kind" and k not in required + optional)
    if extra:
        raise EditError(f"{origin}: {kind}: unexpected key(s) {', '.join(extra)} "
                        f"(allowed: {', '.join(required + optional)})")
    body = {k: copy.deepcopy(v) for k, v in data.items() if k != "kind"}
    for key in ("action", "pre", "set", "when", "condition"):
        if key in body and not isinstance(body[key], Mapping):
            raise EditError(f"{origin}: {kind}.{key}: expected a mapping, "
                            f"got {type(body[key]).__name__}")
    if "action" in body:
        body["action"] = dict(body["action"])
    for key in ("remove_pre", "add", "delete", "remove_effects", "before", "values",
                "add_values", "for_hazards", "consequence_states"):
        if key in body and not isinstance(body[key], list):
            raise EditError(f"{origin}: {kind}.{key}: expected a list, got {body[key]!r}")
    if "name" in body and not isinstance(body["name"], str):
        raise EditError(f"{origin}: {kind}.name: expected a name, got {body['name']!r}")
    if "consume" in body and not isinstance(body["consume"], bool):
        raise EditError(f"{origin}: {kind}.consume: expected true or false, "
                        f"got {body['consume']!r}")
    if kind == "add_state" and body.get("type", "group" if "values" in body else "fact") \
            not in ("fact", "group"):
        raise EditError(f"{origin}: add_state.type: expected fact or group, got {body['type']!r}")
    return Edit(kind, body)


def _find(entries: list[dict[str, Any]], name: str, what: str, edit: Edit) -> dict[str, Any]:
    for entry in entries:
        if entry.get("name") == name:
            return entry
    known = ", ".join(str(e.get("name")) for e in entries) or "none"
    raise EditError(f"edit {edit.kind} {edit.target}: unknown {what} {name!r} (known: {known})")


def _initial_value(d: dict[str, Any], name: str, value: Any) -> None:
    for init in d["initial"]:
        state = init.setdefault("state", {})
        if value is False and name in state:
            del state[name]
        elif value is not False:
            state[name] = value


def apply_edit(model: Model, edit: Edit | Mapping[str, Any],
               provenance: HistoryEntry | None = None) -> Model:
    """Return the model that ``edit`` makes of ``model``; the result is re-validated.

    ``provenance`` (when given) is appended to the new model's history.  Raise EditError
    when the edit names an unknown element or the edited model is invalid.
    """
    if not isinstance(edit, Edit):
        edit = edit_from_dict(edit)
    d = model.to_dict()
    data = copy.deepcopy(dict(edit.data))
    kind = edit.kind
    for key in ("facts", "groups", "actions", "unsafe", "hazards", "mitigations", "knowledge"):
        d.setdefault(key, [])
    if kind == "add_state":
        values = data.get("values")
        is_group = data.get("type", "group" if values is not None else "fact") == "group"
        entry: dict[str, Any] = {"name": data["name"]}
        if is_group:
            entry["values"] = values if values is not None else []
        if data.get("doc"):
            entry["doc"] = data["doc"]
        d["groups" if is_group else "facts"].append(entry)
        if "initial" in data:
            _initial_value(d, data["name"], data["initial"])
    elif kind == "modify_state":
        states = d["facts"] + d["groups"]
        entry = _find(states, data["name"], "state", edit)
        if "doc" in data:
            entry["doc"] = data["doc"]
        if data.get("add_values"):
            if "values" not in entry:
                raise EditError(f"edit modify_state {data['name']}: add_values: "
                                f"{data['name']!r} is a fact, not a group")
            entry["values"] = list(entry["values"]) + list(data["add_values"])
        if "initial" in data:
            _initial_value(d, data["name"], data["initial"])
    elif kind in ("add_action", "add_validation_action", "add_contingency"):
        action = dict(data["action"])
        forced = {"add_validation_action": "validation", "add_contingency": "contingency"}
        if kind in forced:
            if action.get("kind", forced[kind]) != forced[kind]:
                raise EditError(f"edit {kind} {edit.target}: action.kind: must be "
                                f"{forced[kind]}, got {action.get('kind')!r}")
            action["kind"] = forced[kind]
        d["actions"].append(action)
        if kind == "add_validation_action":
            verified = list(action.get("add") or [])
            before = data.get("before") or []
            if before and not verified:
                raise EditError(f"edit {kind} {edit.target}: action.add: a validation action "
                                "that guards other actions must add the fact they require")
            for name in before:
                guarded = _find(d["actions"], name, "action", edit)
                pre = dict(guarded.get("pre") or {})
                pre.update({fact: True for fact in verified})
                guarded["pre"] = pre
                if data.get("consume", True):
                    deletes = list(guarded.get("delete") or [])
                    deletes += [f for f in verified if f not in deletes]
                    guarded["delete"] = deletes
    elif kind == "modify_action":
        action = _find(d["actions"], data["name"], "action", edit)
        pre = dict(action.get("pre") or {})
        for var in data.get("remove_pre") or []:
            if var not in pre:
                raise EditError(f"edit modify_action {data['name']}: remove_pre: "
                                f"{var!r} is not in the precondition")
            del pre[var]
        adds = list(action.get("add") or [])
        deletes = list(action.get("delete") or [])
        sets = dict(action.get("set") or {})
        for var in data.get("remove_effects") or []:
            if var not in adds and var not in deletes and var not in sets:
                raise EditError(f"edit modify_action {data['name']}: remove_effects: "
                                f"{var!r} is not an effect of the action")
            adds = [x for x in adds if x != var]
            deletes = [x for x in deletes if x != var]
            sets.pop(var, None)
        pre.update(data.get("pre") or {})
        adds += [x for x in data.get("add") or [] if x not in adds]
        deletes += [x for x in data.get("delete") or [] if x not in deletes]
        sets.update(data.get("set") or {})
        action["pre"], action["add"], action["delete"], action["set"] = pre, adds, deletes, sets
        for key in ("doc", "agent", "kind"):
            if key in data:
                action[key] = data[key]
    elif kind == "mark_unsafe":
        d["unsafe"].append({k: data[k] for k in ("name", "when", "category", "doc")
                            if k in data})
    elif kind == "add_hazard":
        d["hazards"].append({k: data[k] for k in EDIT_KINDS[kind][0] + EDIT_KINDS[kind][1]
                             if k in data})
    elif kind == "add_mitigation":
        d["mitigations"].append({k: data[k] for k in ("name", "autonomy", "doc") if k in data})
        for name in data.get("for_hazards") or []:
            _find(d["hazards"], name, "hazard", edit)["mitigation"] = data["name"]
    elif kind == "add_knowledge":
        d["knowledge"].append({"text": data["text"], "source": data["source"]})
    for key in ("facts", "groups", "actions", "unsafe", "hazards", "mitigations", "knowledge"):
        if not d[key]:
            del d[key]
    if provenance is not None:
        d.setdefault("history", []).append(_history_dict(provenance))
    try:
        return model_from_dict(d, f"edit {kind} {edit.target}")
    except ModelError as exc:
        raise EditError(str(exc)) from exc


def _history_dict(h: HistoryEntry) -> dict[str, Any]:
    return {"iteration": h.iteration, "kind": h.kind, "target": h.target, "summary": h.summary,
            "question": h.question, "subject": h.subject, "member": h.member,
            "approved_by": h.approved_by}

