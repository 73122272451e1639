"""An optional language-model blue team on any OpenAI-compatible chat endpoint.

:class:`LlmBlueTeam` POSTs each question, with its context and the current model, to
``{url}/chat/completions`` and asks for a JSON object ``{"answer": text, "edits": [...]}``.
Edits that do not validate against the model are rejected (and recorded as such); the
others still wait for approval like any blue-team edit.  Configuration comes from the
arguments or the environment (:data:`ENV_URL`, :data:`ENV_MODEL`, :data:`ENV_KEY`);
nothing is hard-coded.  The HTTP transport is injectable, so tests feed recorded
responses; the default transport uses :mod:`urllib.request` from the standard library.
"""

from __future__ import annotations

import json
import os
import re
import urllib.error
import urllib.request
from typing import Any, Callable, Mapping

from hrrt.blueteam import Answer, BlueTeamError, ProposedEdit, screen_edits
from hrrt.dialogue import Question
from hrrt.model import Model

__all__ = ["ENV_KEY", "ENV_MODEL", "ENV_URL", "LlmBlueTeam", "LlmError", "Transport",
           "urllib_transport"]

ENV_URL = "HRRT_LLM_URL"
ENV_MODEL = "HRRT_LLM_MODEL"
ENV_KEY = "HRRT_LLM_API_KEY"

#: ``transport(url, headers, body, timeout) -> response body``; raise LlmError on failure.
Transport = Callable[[str, Mapping[str, str], bytes, float], bytes]


class LlmError(BlueTeamError):
    """Raise when the endpoint is misconfigured, unreachable or answers nonsense."""


def urllib_transport(url: str, headers: Mapping[str, str], body: bytes,
                     timeout: float) -> bytes:
    """POST ``body`` to ``url`` with urllib and return the response body."""
    request = urllib.request.Request(url, data=body, headers=dict(headers), method="POST")
    try:
        with urllib.request.urlopen(request, timeout=timeout) as response:  # noqa: S310
            return response.read()
    except urllib.error.HTTPError as exc:
        detail = exc.read()[:300].decode("utf-8", "replace")
        raise LlmError(f"LLM endpoint {url}: HTTP {exc.code}: {detail}") from exc
    except (urllib.error.URLError, OSError, ValueError) as exc:
        raise LlmError(f"LLM endpoint {url}: {exc}") from exc


_SYSTEM = """You are the blue team of a human-robot red-teaming (HRRT) session. You answer \
probing safety questions about a STRIPS-like robot model and propose structured edits to it.
Reply with ONE JSON object and nothing else: {"answer": "<short free text>", "edits": [<edit>, \
...]}. Use an empty "edits" list when the model needs no change.
Each edit is an object with a "kind" and its fields:
- add_state: name, optional type ("fact" or "group"), values (group), doc, initial
- modify_state: name, optional doc, add_values (group), initial
- add_action: action (an object: name, doc, agent robot|human|environment, pre, add, delete, set)
- modify_action: name, optional pre (mapping), remove_pre (list), add, delete (lists of facts), \
set (mapping group->value), remove_effects, doc, agent
- mark_unsafe: name, when (mapping), optional category ("safety" or "task"), doc
- add_validation_action: action (with checks: [states], add: [fact it establishes]), \
before (actions that must require it), optional consume (bool)
- add_contingency: action (with trigger: unsafe condition or hazard name)
- add_hazard: name, likelihood 1-5, consequence 1-5, consequence_states (facts), label
- add_mitigation: name, autonomy 0-1, optional doc, for_hazards
- add_knowledge: text, source
Conditions are mappings from state to value: true/false for facts, a value name for groups. \
Use only states, actions and values that exist in the model or that an earlier edit adds. \
Names are lower_snake_case."""


class LlmBlueTeam:
    """A blue-team member backed by an OpenAI-compatible chat-completions endpoint."""

    def __init__(self, url: str, model: str, api_key: str | None = None, *,
                 transport: Transport | None = None, timeout: float = 120.0,
                 temperature: float = 0.0, json_mode: bool = True,
                 member: str | None = None) -> None:
        """Configure the endpoint base ``url`` (``/chat/completions`` is appended) and model."""
        if not url or not isinstance(url, str):
            raise LlmError(f"LLM blue team: no endpoint URL (set {ENV_URL})")
        if not model or not isinstance(model, str):
            raise LlmError(f"LLM blue team: no model name (set {ENV_MODEL})")
        self.url = url.rstrip("/") + "/chat/completions"
        self.model = model
        self.api_key = api_key or None
        self.transport = transport or urllib_transport
        self.timeout = timeout
        self.temperature = temperature
        self.json_mode = json_mode
        self.member = member or f"llm:{model}"
        self.requests: list[dict[str, Any]] = []

    @classmethod
    def from_env(cls, env: Mapping[str, str] | None = None, **kwargs: Any) -> "LlmBlueTeam":
        """Build the adapter from ``HRRT_LLM_URL``, ``HRRT_LLM_MODEL``, ``HRRT_LLM_API_KEY``."""
        env = os.environ if env is None else env
        missing = [name for name in (ENV_URL, ENV_MODEL) if not env.get(name)]
        if missing:
            raise LlmError(f"LLM blue team: set {' and '.join(missing)} (and {ENV_KEY} if the "
                           "endpoint needs a key)")
        return cls(env[ENV_URL], env[ENV_MODEL], env.get(ENV_KEY), **kwargs)

    def request_body(self, question: Question, model: Model) -> dict[str, Any]:
        """Return the chat-completions request for ``question`` about ``model``."""
        lines = [f"Model {model.name} (YAML):", model.to_yaml(), "", f"Question [{question.id}]:",
                 question.text]
        if question.context:
            lines += ["", "Context from the analysis:"] + [f"- {c}" for c in question.context]
        if question.proposals:
            lines += ["", "Candidate edits you may reuse:"]
            lines += [f"- {json.dumps(p, sort_keys=False)}" for p in question.proposals]
        body: dict[str, Any] = {
            "model": self.model,
            "temperature": self.temperature,
            "messages": [{"role": "system", "content": _SYSTEM},
                         {"role": "user", "content": "\n".join(lines)}],
        }
        if self.json_mode:
            body["response_format"] = {"type": "json_object"}
        return body

    def answer(self, question: Question, model: Model, iteration: int) -> Answer:
        """Ask the endpoint and return its answer; edits that do not validate are rejected."""
        body = self.request_body(question, model)
        self.requests.append(body)
        headers = {"Content-Type": "application/json"}
        if self.api_key:
            headers["Authorization"] = f"Bearer {self.api_key}"
        raw = self.transport(self.url, headers, json.dumps(body).encode("utf-8"), self.timeout)
        content = _content(raw, self.url)
        try:
            parsed = parse_reply(content)
        except LlmError as exc:
            return Answer(self.member, "", (), ((content[:200], str(exc)),))
        valid, rejected = screen_edits(model, parsed["edits"], f"LLM answer to {question.id}")
        return Answer(self.member, parsed["answer"], tuple(ProposedEdit(e) for e in valid),
                      tuple(rejected))


def _content(raw: bytes, url: str) -> str:
    try:
        data = json.loads(raw.decode("utf-8"))
        content = data["choices"][0]["message"]["content"]
    except (UnicodeDecodeError, json.JSONDecodeError, KeyError, IndexError, TypeError) as exc:
        raise LlmError(f"LLM endpoint {url}: not a chat-completions response ({exc})") from exc
    if not isinstance(content, str):
        raise LlmError(f"LLM endpoint {url}: the message content is not text")
    return content


_FENCE = re.compile(r"^```(?:json)?\s*(.*?)\s*```$", re.DOTALL)


def parse_reply(content: str) -> dict[str, Any]:
    """Parse the model's reply: a JSON object with ``answer`` and ``edits`` (fences allowed)."""
    text = content.strip()
    match = _FENCE.match(text)
    if match:
        text = match.group(1)
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise LlmError(f"the reply is not JSON: {exc}") from exc
    if not isinstance(data, dict):
        raise LlmError("the reply is not a JSON object")
    answer = data.get("answer", "")
    edits = data.get("edits", [])
    if not isinstance(answer, str):
        raise LlmError("the reply's 'answer' is not text")
    if not isinstance(edits, list):
        raise LlmError("the reply's 'edits' is not a list")
    return {"answer": " ".join(answer.split()), "edits": edits}

