"""HRRT2 must enumerate exactly the possibilities the model's semantics define.

Two checks:

* a reference enumeration written from the model's meaning (assignments as dicts, actions
  applied literal by literal, breadth-first in model order) must agree with ``hrrt2`` on
  every state, count, flagged possibility and example;
* every shipped model under ``models/hrrt`` must give the same result as the implementation
  that produced ``data/hrrt2_digests.json`` (a sha256 per model of the whole result, see
  :func:`result_digest`).  A model file edited since then no longer matches its recorded
  file hash and is skipped (the reference check still covers it when it is listed there).
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import pytest

from hrrt.levels import hrrt2
from hrrt.model import Model, load_model, model_from_dict
from hrrt.statespace import StateSpace

REPO = Path(__file__).resolve().parents[3]
DIGESTS = Path(__file__).resolve().parent / "data" / "hrrt2_digests.json"
DATA = Path(__file__).resolve().parent / "data" / "models"


def result_digest(model: Model, bound: int = 100_000) -> str:
    """Return the sha256 of everything ``hrrt2(model, bound)`` reports, in canonical JSON."""
    r = hrrt2(model, bound=bound)
    summary: dict[str, Any] = {
        "n_initial": r.n_initial, "n_states": r.n_states, "n_possibilities": r.n_possibilities,
        "n_unsafe_states": r.n_unsafe_states, "truncated": r.truncated,
        "states": list(r.states), "per_action": [list(x) for x in r.per_action],
        "entering": [[e.unsafe, e.action, e.count, e.example.source, e.example.action,
                      e.example.target] for e in r.entering],
        "never_applies": list(r.never_applies),
        "unsafe_initial": [list(x) for x in r.unsafe_initial],
        "ever_true": r.ever_true, "always_true": r.always_true, "n_bits": r.space.n_bits,
        "partial": [[p.action, [list(x) for x in p.pre], [list(x) for x in p.effects],
                     list(p.must_enter), list(p.may_enter)] for p in r.partial],
    }
    text = json.dumps(summary, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def file_digest(path: Path) -> str:
    """Return the sha256 of a file's bytes."""
    return hashlib.sha256(path.read_bytes()).hexdigest()


def reference_hrrt2(model: Model, bound: int) -> dict[str, Any]:
    """Enumerate the possibilities of ``model`` from its meaning, without bitmasks.

    A state is the full assignment (a dict in model variable order); an action applies
    when every precondition literal holds, and its successor makes its added facts true,
    its deleted facts false and its groups the values it sets (the model rejects
    contradictory effects, so their order does not matter).
    """
    def holds(state: dict, condition) -> bool:
        return all(state[var] == value for var, value in condition)

    def key(state: dict) -> tuple:
        return tuple(state[v] for v in model.variables)

    def unsafe_of(state: dict) -> frozenset[int]:
        return frozenset(i for i, u in enumerate(model.unsafe) if holds(state, u.when))

    visited: dict[tuple, frozenset[int]] = {}
    queue: list[dict] = []
    unsafe_initial = []
    for init in model.initial:
        state = model.initial_assignment(init)
        flags = unsafe_of(state)
        unsafe_initial += [(init.name, model.unsafe[i].name) for i in sorted(flags)]
        if key(state) not in visited and len(visited) < bound:
            visited[key(state)] = flags
            queue.append(state)
    counts = {a.name: 0 for a in model.actions}
    entering: dict[tuple[int, int], list] = {}
    truncated = False
    head = 0
    while head < len(queue):
        s = queue[head]
        head += 1
        us = visited[key(s)]
        for ai, a in enumerate(model.actions):
            if not holds(s, a.pre):
                continue
            t = dict(s)
            for fact in a.add:
                t[fact] = True
            for fact in a.delete:
                t[fact] = False
            for var, value in a.sets:
                t[var] = value
            counts[a.name] += 1
            ut = visited.get(key(t))
            if ut is None:
                ut = unsafe_of(t)
                if len(visited) < bound:
                    visited[key(t)] = ut
                    queue.append(t)
                else:
                    truncated = True
            for u in sorted(ut - us):
                entry = entering.setdefault((ai, u), [0, s, t])
                entry[0] += 1
    entries = [(model.unsafe[u].name, model.actions[a].name, c, s, t)
               for (a, u), (c, s, t) in sorted(entering.items(), key=lambda kv: kv[0][::-1])]
    return {
        "states": queue, "n_unsafe_states": sum(1 for f in visited.values() if f),
        "per_action": list(counts.items()), "n_possibilities": sum(counts.values()),
        "entering": entries, "truncated": truncated, "unsafe_initial": unsafe_initial,
        "never_applies": [n for n, c in counts.items() if c == 0],
    }


def assert_matches_reference(model: Model, bound: int = 100_000) -> None:
    """Assert that ``hrrt2`` and :func:`reference_hrrt2` report the same possibilities."""
    r = hrrt2(model, bound=bound)
    ref = reference_hrrt2(model, bound)
    decode = r.space.decode
    assert [decode(s) for s in r.states] == ref["states"], model.name
    assert r.n_states == len(ref["states"])
    assert [list(x) for x in r.per_action] == [list(x) for x in ref["per_action"]]
    assert r.n_possibilities == ref["n_possibilities"]
    assert r.n_unsafe_states == ref["n_unsafe_states"]
    assert r.truncated == ref["truncated"]
    assert list(r.unsafe_initial) == ref["unsafe_initial"]
    assert list(r.never_applies) == ref["never_applies"]
    got = [(e.unsafe, e.action, e.count, decode(e.example.source), decode(e.example.target))
           for e in r.entering]
    assert got == ref["entering"], model.name
    assert all(e.example.action == e.action for e in r.entering)


def _shipped_models() -> list[Path]:
    """Return the shipped model files (models/hrrt/**/M*.yaml; the rest are sessions)."""
    return sorted((REPO / "models" / "hrrt").rglob("M*.yaml"))


def _distinct(paths: list[Path]) -> list[Path]:
    """Return the first path of every distinct file content (the levels repeat models)."""
    seen, out = set(), []
    for path in paths:
        digest = file_digest(path)
        if digest not in seen:
            seen.add(digest)
            out.append(path)
    return out


SHIPPED = _shipped_models()


def _toggles(k: int) -> Model:
    actions = []
    for i in range(k):
        actions.append({"name": f"set_{i}", "pre": {f"f{i}": False}, "add": [f"f{i}"]})
        actions.append({"name": f"clear_{i}", "pre": {f"f{i}": True}, "delete": [f"f{i}"]})
    return model_from_dict({
        "format": "hrrt-model/1", "name": f"toggles_{k}", "facts": [f"f{i}" for i in range(k)],
        "initial": [{"name": "zero"}], "actions": actions,
        "unsafe": [{"name": "both", "when": {"f0": True, "f1": True}}]})


def _ladder(k: int, toggle_count: int = 0) -> Model:
    values = [f"v{j}" for j in range(k)]
    actions: list[dict[str, Any]] = [
        {"name": f"step_{j}", "pre": {"step": values[j]}, "set": {"step": values[j + 1]}}
        for j in range(k - 1)]
    actions.append({"name": "finish", "pre": {"step": values[-1], "done": False},
                    "add": ["done"]})
    for i in range(toggle_count):
        actions.append({"name": f"set_{i}", "pre": {f"f{i}": False}, "add": [f"f{i}"]})
        actions.append({"name": f"clear_{i}", "pre": {f"f{i}": True}, "delete": [f"f{i}"]})
    return model_from_dict({
        "format": "hrrt-model/1", "name": f"ladder_{k}",
        "facts": ["done"] + [f"f{i}" for i in range(toggle_count)],
        "groups": [{"name": "step", "values": values}], "initial": [{"name": "bottom"}],
        "actions": actions,
        "unsafe": [{"name": "top", "when": {"step": values[-1], "done": True}}]})


def _dials(k: int, n: int = 4) -> Model:
    values = [f"p{j}" for j in range(n)]
    return model_from_dict({
        "format": "hrrt-model/1", "name": f"dials_{k}",
        "groups": [{"name": f"d{i}", "values": values} for i in range(k)],
        "initial": [{"name": "zero"}],
        "actions": [{"name": f"turn_{i}_{j}", "pre": {f"d{i}": values[j]},
                     "set": {f"d{i}": values[(j + 1) % n]}} for i in range(k) for j in range(n)],
        "unsafe": [{"name": "top", "when": {"d0": values[-1], "d1": values[-1]}}]})


def _mixed() -> Model:
    """Return a model whose actions are anchored on two groups, on facts only, or on none."""
    return model_from_dict({
        "format": "hrrt-model/1", "name": "mixed", "facts": ["lit", "armed"],
        "groups": [{"name": "mode", "values": ["idle", "run", "fast"]},
                   {"name": "door", "values": ["shut", "ajar", "open", "wide", "gone"]}],
        "initial": [{"name": "a"}, {"name": "b", "state": {"mode": "run", "lit": True}},
                    {"name": "a_again"}],
        "actions": [
            {"name": "arm", "pre": {"armed": False}, "add": ["armed"]},
            {"name": "go", "pre": {"mode": "idle", "door": "shut"}, "set": {"mode": "run"}},
            {"name": "faster", "pre": {"mode": "run"}, "set": {"mode": "fast"}},
            {"name": "open", "pre": {"door": "shut", "armed": True}, "set": {"door": "open"}},
            {"name": "widen", "pre": {"door": "open"}, "set": {"door": "wide"},
             "add": ["lit"]},
            {"name": "stop", "pre": {"mode": "fast"}, "set": {"mode": "idle"},
             "delete": ["armed"]},
            {"name": "shut", "pre": {"door": "wide", "mode": "idle"}, "set": {"door": "shut"}},
            {"name": "flick", "add": ["lit"]},
            {"name": "dark", "pre": {"lit": True}, "delete": ["lit"]},
        ],
        "unsafe": [{"name": "open_fast", "when": {"door": "wide", "mode": "fast"}},
                   {"name": "lit_armed", "when": {"lit": True, "armed": True}}]})


SYNTHETIC = {
    "toggles_6": lambda: _toggles(6), "ladder_50": lambda: _ladder(50),
    "ladder_9_x_toggles": lambda: _ladder(9, 4), "dials_3": lambda: _dials(3),
    "mixed": _mixed,
}


@pytest.mark.parametrize("name", sorted(SYNTHETIC))
def test_synthetic_models_match_the_reference(name):
    assert_matches_reference(SYNTHETIC[name]())


@pytest.mark.parametrize("name", sorted(SYNTHETIC))
def test_compiled_actions_agree_with_the_mask_table(name):
    model = SYNTHETIC[name]()
    space = StateSpace(model)
    assert len(space.table) == len(space.actions) == len(model.actions)
    for i, (action, compiled, masks) in enumerate(zip(model.actions, space.actions,
                                                       space.table)):
        assert compiled == space.compile_action(action, i)
        assert (compiled.name, compiled.index) == (action.name, i)
        assert (compiled.index, compiled.pos, compiled.neg, compiled.keep, compiled.add) == masks
        assert (compiled.pos, compiled.neg) == space.masks(action.pre)


@pytest.mark.parametrize("bound", [1, 2, 7, 30])
def test_bounded_enumeration_matches_the_reference(bound):
    assert_matches_reference(_mixed(), bound)
    assert_matches_reference(_ladder(9, 4), bound)


@pytest.mark.parametrize("path", [DATA / "switches.yaml", DATA / "dial.yaml"]
                         + _distinct([p for p in SHIPPED if p.name == "M0.yaml"]),
                         ids=lambda p: p.relative_to(p.parents[2]).as_posix())
def test_shipped_models_match_the_reference(path):
    assert_matches_reference(load_model(path))


@pytest.mark.slow
def test_the_largest_shipped_model_matches_the_reference():
    path = REPO / "models" / "hrrt" / "mars_science" / "run" / "levels" / "M10-L2.yaml"
    if not path.exists():
        pytest.skip(f"{path} is no longer shipped")
    assert_matches_reference(load_model(path))


def test_every_shipped_model_gives_its_recorded_result():
    recorded = json.loads(DIGESTS.read_text(encoding="utf-8"))
    checked = 0
    for path in SHIPPED:
        entry = recorded.get(str(path.relative_to(REPO)))
        if entry is None or entry["file_sha256"] != file_digest(path):
            continue  # added or edited after the digests were recorded
        assert result_digest(load_model(path)) == entry["result_sha256"], path
        checked += 1
    assert checked >= len(recorded) // 2, "most recorded models are gone or edited"


def record_digests() -> None:
    """Write data/hrrt2_digests.json from the current implementation (run as a script)."""
    out = {str(p.relative_to(REPO)): {"file_sha256": file_digest(p),
                                      "result_sha256": result_digest(load_model(p))}
           for p in SHIPPED}
    DIGESTS.write_text(json.dumps(out, indent=1, sort_keys=True) + "\n", encoding="utf-8")


if __name__ == "__main__":
    record_digests()
