"""An optional language-model blue team on any OpenAI-compatible chat endpoint.

:class:`LlmBlueTeam` POSTs each question, with its context and the current model, to
``{url}/chat/completions`` and asks for a JSON object ``{"answer": text, "edits": [...]}``.
Edits that do not validate against the model are rejected (and recorded as such); the
others still wait for approval like any blue-team edit.  Configuration comes from the
arguments or the environment (:data:`ENV_URL`, :data:`ENV_MODEL`, :data:`ENV_KEY`);
nothing is hard-coded.

Requests are synchronous: the red-teaming loop waits for each answer.  An answer with
HTTP 429 or 5xx is retried a few times (``retries``) after an exponential back-off
(``backoff``, doubled each time), or after the server's ``Retry-After`` in seconds when that
is longer; no wait exceeds ``max_wait``.  Every other failure is final and raises
:class:`LlmError`: another HTTP status, a refused connection, a body that is not a
chat-completions response, and a request that is not answered within ``timeout`` seconds
(it is not retried: the model would start again from scratch).  A reply whose content is
not the asked-for JSON is not an error of the endpoint: it becomes an answer with no edit
and the reply recorded as rejected.

The default transport uses :mod:`urllib.request` from the standard library and honours the
user's proxy variables, except for a loopback endpoint (``localhost``, ``127.0.0.0/8``,
``::1``), which is always reached directly.  The transport is injectable, so tests can feed
recorded responses.
"""

from __future__ import annotations

import http.client
import ipaddress
import json
import math
import os
import re
import socket
import time
import urllib.error
import urllib.parse
import urllib.request
from typing import Any, Callable, Mapping

from hrrt.blueteam import Answer, BlueTeamError, ProposedEdit, screen_edits
from hrrt.dialogue import Question
from hrrt.model import Model

__all__ = ["DEFAULT_BACKOFF", "DEFAULT_MAX_WAIT", "DEFAULT_RETRIES", "DEFAULT_TIMEOUT",
           "ENV_KEY", "ENV_MODEL", "ENV_URL", "LlmBlueTeam", "LlmError", "LlmHttpError",
           "LlmTimeout", "Transport", "is_loopback", "retry_after_seconds",
           "urllib_transport"]

ENV_URL = "HRRT_LLM_URL"
ENV_MODEL = "HRRT_LLM_MODEL"
ENV_KEY = "HRRT_LLM_API_KEY"

DEFAULT_TIMEOUT = 120.0  # seconds per request
DEFAULT_RETRIES = 3
DEFAULT_BACKOFF = 1.0  # seconds before the first retry
DEFAULT_MAX_WAIT = 60.0  # seconds, the longest wait before a retry

#: ``transport(url, headers, body, timeout) -> response body``; raise LlmError on failure
#: (:class:`LlmHttpError` for an HTTP error status, which may be retried).
Transport = Callable[[str, Mapping[str, str], bytes, float], bytes]


class LlmError(BlueTeamError):
    """Raise when the endpoint is misconfigured, unreachable or answers nonsense."""


class LlmHttpError(LlmError):
    """Raise when the endpoint answers with an HTTP error status."""

    def __init__(self, message: str, status: int, retry_after: float | None = None) -> None:
        """Keep the ``status`` and the ``Retry-After`` delay in seconds (None: not given)."""
        super().__init__(message)
        self.status = status
        self.retry_after = retry_after

    @property
    def retryable(self) -> bool:
        """Return whether the status is one that is retried: 429 or 5xx."""
        return self.status == 429 or 500 <= self.status <= 599


class LlmTimeout(LlmError):
    """Raise when the endpoint does not answer within the request's timeout."""


def retry_after_seconds(value: str | None) -> float | None:
    """Return the delay of a ``Retry-After`` header in seconds; None if absent or a date.

    Only the delay-seconds form is read (``120``; a decimal such as ``1.5`` is accepted
    too); the HTTP-date form and anything unreadable give None (the back-off applies).
    """
    if value is None:
        return None
    try:
        seconds = float(value.strip())
    except ValueError:
        return None
    if not math.isfinite(seconds) or seconds < 0:
        return None
    return seconds


def is_loopback(host: str) -> bool:
    """Return whether ``host`` names this machine: localhost, 127.0.0.0/8 or ::1."""
    name = host.strip("[]").lower().rstrip(".")
    if name == "localhost" or name.endswith(".localhost"):
        return True
    try:
        return ipaddress.ip_address(name).is_loopback
    except ValueError:
        return False


def _opener(url: str) -> urllib.request.OpenerDirector:
    host = urllib.parse.urlsplit(url).hostname or ""
    if is_loopback(host):
        # No proxy for this machine, whatever HTTP_PROXY or NO_PROXY say.
        return urllib.request.build_opener(urllib.request.ProxyHandler({}))
    return urllib.request.build_opener()


def _timed_out(exc: BaseException) -> bool:
    if isinstance(exc, (socket.timeout, TimeoutError)):
        return True
    return isinstance(exc, urllib.error.URLError) and isinstance(
        exc.reason, (socket.timeout, TimeoutError))


def urllib_transport(url: str, headers: Mapping[str, str], body: bytes,
                     timeout: float) -> bytes:
    """POST ``body`` to ``url`` with urllib and return the response body.

    ``timeout`` bounds the connection, the wait for the response and each read, and the
    whole response must have arrived within it (checked between reads).  Raise
    :class:`LlmHttpError` for an HTTP error status, :class:`LlmTimeout` when the time is
    up and :class:`LlmError` for any other failure.
    """
    request = urllib.request.Request(url, data=body, headers=dict(headers), method="POST")
    deadline = time.monotonic() + timeout
    late = LlmTimeout(f"LLM endpoint {url}: no complete answer within the timeout of "
                      f"{timeout:g} s (not retried)")
    try:
        with _opener(url).open(request, timeout=timeout) as response:
            chunks = []
            while True:
                chunk = response.read(65536)
                if time.monotonic() > deadline:
                    raise late
                if not chunk:
                    return b"".join(chunks)
                chunks.append(chunk)
    except urllib.error.HTTPError as exc:
        try:
            detail = " ".join(exc.read()[:300].decode("utf-8", "replace").split())
        except (OSError, ValueError):
            detail = ""
        retry_after = retry_after_seconds(exc.headers.get("Retry-After") if exc.headers
                                          else None)
        raise LlmHttpError(f"LLM endpoint {url}: HTTP {exc.code} {exc.reason}"
                           + (f": {detail}" if detail else ""), exc.code, retry_after) from exc
    except LlmError:
        raise
    except (urllib.error.URLError, http.client.HTTPException, OSError, ValueError) as exc:
        if _timed_out(exc):
            raise late from exc
        reason = exc.reason if isinstance(exc, urllib.error.URLError) else exc
        raise LlmError(f"LLM endpoint {url}: {reason}") from exc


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
                 transport: Transport | None = None, timeout: float = DEFAULT_TIMEOUT,
                 retries: int = DEFAULT_RETRIES, backoff: float = DEFAULT_BACKOFF,
                 max_wait: float = DEFAULT_MAX_WAIT, temperature: float = 0.0,
                 json_mode: bool = True, member: str | None = None,
                 sleep: Callable[[float], None] = time.sleep,
                 progress: Callable[[str], None] | None = None) -> None:
        """Configure the endpoint base ``url`` (``/chat/completions`` is appended) and model.

        ``timeout`` is the most seconds one request may take; ``retries`` the most retries
        of a request answered with HTTP 429 or 5xx, the first after ``backoff`` seconds and
        each next one after twice as long, or after the server's ``Retry-After`` when it
        asks for longer, and never after more than ``max_wait`` seconds.  ``sleep`` waits
        and ``progress`` (if given) is told of each retry.
        """
        if not url or not isinstance(url, str):
            raise LlmError(f"LLM blue team: no endpoint URL (set {ENV_URL})")
        if not model or not isinstance(model, str):
            raise LlmError(f"LLM blue team: no model name (set {ENV_MODEL})")
        if urllib.parse.urlsplit(url).scheme not in ("http", "https"):
            raise LlmError(f"LLM blue team: endpoint URL {url!r} is not http:// or https://")
        _seconds("timeout", timeout, positive=True)
        _seconds("backoff", backoff)
        _seconds("max_wait", max_wait)
        if isinstance(retries, bool) or not isinstance(retries, int) or retries < 0:
            raise LlmError(f"LLM blue team: retries must be a non-negative integer, "
                           f"got {retries!r}")
        self.url = url.rstrip("/") + "/chat/completions"
        self.model = model
        self.api_key = api_key or None
        self.transport = transport or urllib_transport
        self.timeout = float(timeout)
        self.retries = retries
        self.backoff = float(backoff)
        self.max_wait = float(max_wait)
        self.temperature = temperature
        self.json_mode = json_mode
        self.member = member or f"llm:{model}"
        self.sleep = sleep
        self.progress = progress
        self.requests: list[dict[str, Any]] = []
        #: The seconds waited before each retry, over all requests.
        self.waits: list[float] = []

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
        raw = self._post(headers, json.dumps(body).encode("utf-8"), question.id)
        content = _content(raw, self.url)
        try:
            parsed = parse_reply(content)
        except LlmError as exc:
            return Answer(self.member, "", (), ((content[:200], str(exc)),))
        valid, rejected = screen_edits(model, parsed["edits"], f"LLM answer to {question.id}")
        return Answer(self.member, parsed["answer"], tuple(ProposedEdit(e) for e in valid),
                      tuple(rejected))

    def wait_before_retry(self, retry: int, retry_after: float | None) -> float:
        """Return the seconds to wait before retry number ``retry`` (1 for the first)."""
        wait = self.backoff * 2.0 ** (retry - 1)
        if retry_after is not None:
            wait = max(wait, retry_after)
        return min(wait, self.max_wait)

    def _post(self, headers: Mapping[str, str], body: bytes, question_id: str) -> bytes:
        attempt = 1
        while True:
            try:
                return self.transport(self.url, headers, body, self.timeout)
            except LlmHttpError as exc:
                if not exc.retryable or attempt > self.retries:
                    if attempt == 1:
                        raise
                    raise LlmHttpError(f"{exc} (gave up after {attempt} attempts)",
                                       exc.status, exc.retry_after) from exc
                wait = self.wait_before_retry(attempt, exc.retry_after)
                if self.progress is not None:
                    asked = ("" if exc.retry_after is None
                             else f", Retry-After {exc.retry_after:g} s")
                    self.progress(f"LLM endpoint: HTTP {exc.status}{asked} on {question_id}; "
                                  f"retry {attempt} of {self.retries} in {wait:g} s")
                self.waits.append(wait)
                self.sleep(wait)
                attempt += 1


def _seconds(name: str, value: Any, positive: bool = False) -> None:
    if (isinstance(value, bool) or not isinstance(value, (int, float))
            or not math.isfinite(value) or value < 0 or (positive and value == 0)):
        kind = "positive" if positive else "non-negative"
        raise LlmError(f"LLM blue team: {name} must be a {kind} number of seconds, "
                       f"got {value!r}")


def _content(raw: bytes, url: str) -> str:
    try:
        data = json.loads(raw.decode("utf-8"))
        content = data["choices"][0]["message"]["content"]
    except (UnicodeDecodeError, json.JSONDecodeError, KeyError, IndexError, TypeError) as exc:
        start = raw[:80].decode("utf-8", "replace")
        raise LlmError(f"LLM endpoint {url}: not a chat-completions response ({exc}); "
                       f"the body starts {start!r}") from exc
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

