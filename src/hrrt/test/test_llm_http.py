"""Tests of the LLM blue team against a real chat-completions server on 127.0.0.1.

:class:`ChatServer` is a :class:`http.server.ThreadingHTTPServer` in a thread of the test
process that speaks the chat-completions protocol; the adapter reaches it through its own
urllib transport, and ``hrrt redteam --blue llm`` through a child process, exactly as a user
runs it.  The server answers each question with the answer the maintainers recorded for it in
models/hrrt/lunar_habitat/session.yaml (as JSON, the way a model is asked to reply), or with
the failure a test scripts: HTTP 429 and 500, a reply slower than the timeout, a body that
is not JSON, an edit that does not validate.  It keeps every request with its arrival time
on its own clock, so the tests count the attempts and measure the waits between them.

The user's proxy variables point at a second server, which must never see a request for the
loopback endpoint.  No test reaches beyond 127.0.0.1 and no API key is needed.
"""

from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field, replace
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any, Callable

import pytest

from hrrt.blueteam import ApproveAll, RecordedApproval, ReplayBlueTeam, Session
from hrrt.dialogue import root_questions, trees_for
from hrrt.levels import findings, hrrt2, hrrt3
from hrrt.llm import (
    DEFAULT_BACKOFF,
    DEFAULT_MAX_WAIT,
    DEFAULT_RETRIES,
    DEFAULT_TIMEOUT,
    LlmBlueTeam,
    LlmError,
    LlmHttpError,
    LlmTimeout,
    is_loopback,
    retry_after_seconds,
)
from hrrt.model import load_model
from hrrt.redteam import red_team

HERE = Path(__file__).resolve().parent
SRC = str(HERE.parent)
LUNAR = HERE.parents[2] / "models" / "hrrt" / "lunar_habitat"
M0 = LUNAR / "M0.yaml"
RECORDED = LUNAR / "session.yaml"
FIRST = "enters_unsafe:arm_moving_near_astronaut"  # the first question a run asks
APPROACH = "unchecked_change:approach_sample:arm_moving=true:arm_moving_near_astronaut"
PROXY_VARIABLES = ("HTTP_PROXY", "http_proxy", "HTTPS_PROXY", "https_proxy", "ALL_PROXY",
                   "all_proxy", "NO_PROXY", "no_proxy")


# -- the server -----------------------------------------------------------------------------------
@dataclass(frozen=True)
class Reply:
    """What the server sends for one request: a status, headers, a body, after a delay."""

    status: int = 200
    body: bytes = b""
    headers: dict[str, str] = field(default_factory=dict)
    delay: float = 0.0  # seconds before the reply


@dataclass(frozen=True)
class Received:
    """One request as the server saw it, with its arrival on the server's clock."""

    n: int
    at: float  # time.monotonic() of the server
    path: str
    headers: dict[str, str]
    body: bytes

    @property
    def question(self) -> str:
        """Return the id of the question the request asks."""
        text = json.loads(self.body)["messages"][1]["content"]
        return text.split("Question [", 1)[1].split("]", 1)[0]


Script = Callable[[Received], Reply]


def completion(content: str) -> Reply:
    """Return a chat-completions response whose message is ``content``."""
    body = {"id": "test", "object": "chat.completion", "created": 0, "model": "test-model",
            "choices": [{"index": 0, "finish_reason": "stop",
                         "message": {"role": "assistant", "content": content}}]}
    return Reply(200, json.dumps(body).encode("utf-8"), {"Content-Type": "application/json"})


def reply(answer: str, edits: list[Any]) -> Reply:
    """Return a completion that answers with ``answer`` and ``edits`` as the JSON asked for."""
    return completion(json.dumps({"answer": answer, "edits": edits}))


def error(status: int, retry_after: str | None = None) -> Reply:
    """Return an HTTP error in the OpenAI error format, with ``Retry-After`` if given."""
    headers = {"Content-Type": "application/json"}
    if retry_after is not None:
        headers["Retry-After"] = retry_after
    body = json.dumps({"error": {"message": f"test server says {status}", "type": "test"}})
    return Reply(status, body.encode("utf-8"), headers)


class ChatServer:
    """A chat-completions endpoint on 127.0.0.1 that answers each request by ``script``."""

    def __init__(self, script: Script) -> None:
        """Listen on a free port of 127.0.0.1 and answer in threads of this process."""
        self.script = script
        self.requests: list[Received] = []
        self.stopping = threading.Event()
        self._lock = threading.Lock()
        owner = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:  # noqa: N802 (the http.server name)
                at = time.monotonic()
                body = self.rfile.read(int(self.headers.get("Content-Length") or 0))
                with owner._lock:
                    received = Received(len(owner.requests) + 1, at, self.path,
                                        dict(self.headers.items()), body)
                    owner.requests.append(received)
                answer = owner.script(received)
                if answer.delay and owner.stopping.wait(answer.delay):
                    return
                try:
                    self.send_response(answer.status)
                    for key, value in answer.headers.items():
                        self.send_header(key, value)
                    self.send_header("Content-Length", str(len(answer.body)))
                    self.end_headers()
                    self.wfile.write(answer.body)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up (a timeout test)

            def log_message(self, format: str, *args: Any) -> None:
                pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)

    @property
    def base(self) -> str:
        """Return ``http://127.0.0.1:PORT``."""
        return f"http://127.0.0.1:{self.httpd.server_address[1]}"

    @property
    def url(self) -> str:
        """Return the endpoint base URL an adapter is given (``/chat/completions`` added)."""
        return f"{self.base}/v1"

    def settle(self, n: int, within: float = 10.0) -> int:
        """Wait until ``n`` requests have arrived (or ``within`` seconds); return the count.

        A client that timed out may have given up before this server read its request.
        """
        end = time.monotonic() + within
        while len(self.requests) < n and time.monotonic() < end:
            time.sleep(0.01)
        return len(self.requests)

    def gaps(self) -> list[float]:
        """Return the seconds between consecutive requests, on the server's clock."""
        times = [r.at for r in self.requests]
        return [b - a for a, b in zip(times, times[1:])]

    def __enter__(self) -> "ChatServer":
        self.thread.start()
        return self

    def __exit__(self, *exc: Any) -> None:
        self.stopping.set()
        self.httpd.shutdown()
        self.httpd.server_close()
        self.thread.join(timeout=10)


def recorded_answers() -> dict[str, Reply]:
    """Return, by question id, the maintainers' recorded answer as a model's reply."""
    session = Session.load(RECORDED)
    return {e.question: reply(e.answer, [x.edit for x in e.edits]) for e in session.entries}


def maintainers() -> Script:
    """Return a script that answers as the recorded session (no edit where none is recorded)."""
    answers = recorded_answers()
    return lambda r: answers.get(r.question, reply("No change.", []))


def sequence(*replies: Reply) -> Script:
    """Return a script that sends ``replies`` in turn, the last one for every later request."""
    return lambda r: replies[min(r.n, len(replies)) - 1]


# -- fixtures -------------------------------------------------------------------------------------
@pytest.fixture
def proxy():
    """Yield a server that plays the user's HTTP proxy; it answers as a chat endpoint."""
    with ChatServer(lambda r: reply("through the proxy", [])) as server:
        yield server


@pytest.fixture
def proxied(monkeypatch, proxy):
    """Point this process's proxy variables at ``proxy``, with no NO_PROXY."""
    for name in PROXY_VARIABLES:
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("HTTP_PROXY", proxy.base)
    monkeypatch.setenv("http_proxy", proxy.base)
    return proxy


@pytest.fixture(scope="module")
def m0():
    return load_model(M0)


@pytest.fixture(scope="module")
def question(m0):
    r2 = hrrt2(m0)
    roots = root_questions(trees_for(m0), m0, findings(m0, r2, hrrt3(m0, r2)))
    return next(q for _, _, q in roots if q.id == APPROACH)


def _llm(server: ChatServer, **kwargs: Any) -> LlmBlueTeam:
    kwargs.setdefault("backoff", 0.01)
    kwargs.setdefault("timeout", 30.0)
    return LlmBlueTeam(server.url, "test-model", "test-key", **kwargs)


APPROACH_EDITS = [{"kind": "modify_action", "name": "approach_sample",
                   "pre": {"astronaut_in_workspace": False}}]


# -- the adapter against the server ---------------------------------------------------------------
def test_answer_over_http_bypasses_the_proxy_for_loopback(proxied, m0, question):
    with ChatServer(sequence(reply(" Check  the workspace. ", APPROACH_EDITS))) as server:
        answer = _llm(server).answer(question, m0, 1)
    assert [r.path for r in server.requests] == ["/v1/chat/completions"]
    sent = server.requests[0]
    assert sent.headers["Authorization"] == "Bearer test-key"
    assert sent.headers["Content-Type"] == "application/json"
    request = json.loads(sent.body)
    assert request["model"] == "test-model" and sent.question == APPROACH
    assert answer.text == "Check the workspace."
    assert [e.data for e in answer.edits] == APPROACH_EDITS and answer.rejected == ()
    assert proxied.requests == []


def test_other_hosts_still_go_through_the_users_proxy(proxied, m0, question):
    llm = LlmBlueTeam("http://llm.example.invalid/v1", "test-model", timeout=30.0)
    answer = llm.answer(question, m0, 1)
    assert [r.path for r in proxied.requests] == ["http://llm.example.invalid/v1/chat/completions"]
    assert answer.text == "through the proxy"


def test_retry_after_is_honoured_on_429(m0, question):
    with ChatServer(sequence(error(429, "1"), reply("ok", []))) as server:
        llm = _llm(server, retries=3, backoff=0.01)
        answer = llm.answer(question, m0, 1)
    assert answer.text == "ok" and len(server.requests) == 2
    assert llm.waits == [1.0]
    (gap,) = server.gaps()
    assert 0.95 <= gap < 10.0, gap


def test_backoff_doubles_on_500(m0, question):
    with ChatServer(sequence(error(500), error(502), reply("ok", []))) as server:
        llm = _llm(server, retries=2, backoff=0.2)
        answer = llm.answer(question, m0, 1)
    assert answer.text == "ok" and len(server.requests) == 3
    assert llm.waits == [0.2, 0.4]
    first, second = server.gaps()
    assert 0.19 <= first < 10.0 and 0.39 <= second < 10.0, (first, second)


def test_retry_after_is_capped(m0, question):
    with ChatServer(sequence(error(503, "3600"), reply("ok", []))) as server:
        llm = _llm(server, max_wait=0.3)
        assert llm.answer(question, m0, 1).text == "ok"
    assert llm.waits == [0.3]
    (gap,) = server.gaps()
    assert 0.29 <= gap < 10.0, gap


@pytest.mark.parametrize("status,retry_after", [(429, "0"), (500, None)])
def test_gives_up_after_the_retries(m0, question, status, retry_after):
    with ChatServer(sequence(error(status, retry_after))) as server:
        llm = _llm(server, retries=2)
        with pytest.raises(LlmHttpError, match=rf"HTTP {status} .*test server says {status}.*"
                                               r"gave up after 3 attempts") as caught:
            llm.answer(question, m0, 1)
    assert caught.value.status == status
    assert len(server.requests) == 3 and llm.waits == [0.01, 0.02]


def test_no_retry_when_retries_is_zero(m0, question):
    with ChatServer(sequence(error(503))) as server:
        with pytest.raises(LlmHttpError, match="HTTP 503") as caught:
            _llm(server, retries=0).answer(question, m0, 1)
    assert "gave up" not in str(caught.value) and len(server.requests) == 1


def test_other_client_errors_are_not_retried(m0, question):
    with ChatServer(sequence(error(401))) as server:
        with pytest.raises(LlmHttpError, match="HTTP 401 Unauthorized: .*test server says 401"):
            _llm(server, retries=3).answer(question, m0, 1)
    assert len(server.requests) == 1


def test_a_slow_answer_times_out_and_is_not_retried(m0, question):
    slow = replace(completion("{}"), delay=30.0)
    with ChatServer(sequence(slow)) as server:
        with pytest.raises(LlmTimeout, match="no complete answer within the timeout of 0.3 s"):
            _llm(server, timeout=0.3, retries=3).answer(question, m0, 1)
        assert server.settle(1) == 1


def test_a_body_that_is_not_json_is_an_error(m0, question):
    with ChatServer(sequence(Reply(200, b"<html>upstream busy</html>"))) as server:
        with pytest.raises(LlmError, match="not a chat-completions response .*<html>upstream"):
            _llm(server, retries=3).answer(question, m0, 1)
    assert len(server.requests) == 1


def test_a_reply_that_is_not_json_is_rejected(m0, question):
    with ChatServer(sequence(completion("I would add a check first."))) as server:
        answer = _llm(server).answer(question, m0, 1)
    assert answer.edits == () and answer.text == ""
    assert answer.rejected[0][0] == "I would add a check first."
    assert "the reply is not JSON" in answer.rejected[0][1]


def test_a_refused_connection_is_an_error():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    llm = LlmBlueTeam(f"http://127.0.0.1:{port}/v1", "test-model", timeout=5.0)
    with pytest.raises(LlmError, match=f"127.0.0.1:{port}/v1/chat/completions: .*refused"):
        llm.answer(_general(), load_model(M0), 1)


def _general():
    from hrrt.dialogue import Question

    return Question("q", "q", "general", "Anything?", (), (), None)


def test_red_team_in_process_keeps_every_answer_in_the_given_session(tmp_path, m0):
    answers = recorded_answers()

    def script(r: Received) -> Reply:
        return error(500) if r.n >= 4 else answers[r.question]

    session = Session(m0.name, autosave=tmp_path / "session.yaml")
    with ChatServer(script) as server:
        with pytest.raises(LlmHttpError, match="HTTP 500"):
            red_team(m0, _llm(server, retries=1), ApproveAll(), iterations=3, session=session)
    on_disk = Session.load(tmp_path / "session.yaml")
    assert [e.question for e in on_disk.entries] == [r.question for r in server.requests[:3]]
    assert [e.to_dict() for e in on_disk.entries] == [e.to_dict() for e in session.entries]
    replayed = red_team(m0, ReplayBlueTeam(on_disk), RecordedApproval(), iterations=1)
    applied = replayed.iterations[0].result.history
    assert {h.question for h in applied} <= {e.question for e in on_disk.entries}
    assert len(applied) == sum(len(e.edits) for e in on_disk.entries) > 0


@pytest.mark.parametrize("value,seconds", [("1", 1.0), (" 120 ", 120.0), ("1.5", 1.5),
                                           ("0", 0.0), ("-3", None), ("nan", None),
                                           ("Wed, 21 Oct 2015 07:28:00 GMT", None), (None, None)])
def test_retry_after_seconds(value, seconds):
    assert retry_after_seconds(value) == seconds


@pytest.mark.parametrize("host,loopback", [("127.0.0.1", True), ("127.1.2.3", True),
                                           ("localhost", True), ("LOCALHOST.", True),
                                           ("::1", True), ("[::1]", True), ("10.0.0.1", False),
                                           ("llm.example.com", False), ("", False)])
def test_is_loopback(host, loopback):
    assert is_loopback(host) is loopback


@pytest.mark.parametrize("kwargs,message", [
    ({"timeout": 0}, "timeout must be a positive number of seconds"),
    ({"backoff": -1}, "backoff must be a non-negative number"),
    ({"max_wait": float("inf")}, "max_wait must be a non-negative number"),
    ({"retries": -1}, "retries must be a non-negative integer"),
    ({"retries": True}, "retries must be a non-negative integer"),
])
def test_bad_policy_is_refused(kwargs, message):
    with pytest.raises(LlmError, match=message):
        LlmBlueTeam("http://127.0.0.1:1/v1", "m", **kwargs)
    with pytest.raises(LlmError, match="is not http:// or https://"):
        LlmBlueTeam("127.0.0.1:8000/v1", "m")


# -- hrrt redteam --blue llm, as a user runs it ---------------------------------------------------
def _hrrt(server: ChatServer, proxy: ChatServer, *args: str) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items()
           if k not in PROXY_VARIABLES and not k.startswith("HRRT_LLM_")}
    env["PYTHONPATH"] = os.pathsep.join(p for p in (SRC, os.environ.get("PYTHONPATH")) if p)
    env.update({"HRRT_LLM_URL": server.url, "HRRT_LLM_MODEL": "test-model",
                "HRRT_LLM_API_KEY": "test-key", "HTTP_PROXY": proxy.base,
                "http_proxy": proxy.base})
    return subprocess.run([sys.executable, "-m", "hrrt.cli", "redteam", "--model", str(M0),
                           "--iterations", "5", "--blue", "llm", "--approve", "all", *args],
                          capture_output=True, text=True, env=env, timeout=300, check=False)


def _turns(session: Session) -> list[tuple[str, str, list[Any]]]:
    return [(e.question, e.answer, [x.edit for x in e.edits]) for e in session.entries]


@pytest.fixture(scope="module")
def recorded() -> Session:
    return Session.load(RECORDED)


@pytest.mark.slow
def test_redteam_dialogue_over_http(tmp_path, proxy, recorded):
    out = tmp_path / "run"
    with ChatServer(maintainers()) as server:
        result = _hrrt(server, proxy, "--out", str(out), "--llm-timeout", "60",
                       "--llm-retries", "2", "--llm-backoff", "0.01")
    assert result.returncode == 0, result.stderr
    assert "3 hypotheses (M0, M1, M2) after 3 iteration(s), stopped at saturation; " \
           "12 edit(s) applied" in result.stdout
    session = Session.load(out / "session.yaml")
    assert len(session.entries) == len(server.requests) == len(recorded.entries) == 19
    assert [r.question for r in server.requests] == [e.question for e in session.entries]
    assert _turns(session) == _turns(recorded)
    assert {e.member for e in session.entries} == {"llm:test-model"}
    assert {(x.approved, x.by) for e in session.entries for x in e.edits} == {
        (True, "policy:approve-all")}
    assert all(r.headers["Authorization"] == "Bearer test-key" for r in server.requests)
    assert proxy.requests == []


@pytest.mark.slow
def test_redteam_over_http_rides_out_429_and_500(tmp_path, proxy, recorded):
    answers = recorded_answers()

    def script(r: Received) -> Reply:
        if r.n == 2:
            return error(429, "1")
        if r.n in (5, 6):
            return error(500)
        return answers.get(r.question, reply("No change.", []))

    out = tmp_path / "run"
    with ChatServer(script) as server:
        result = _hrrt(server, proxy, "--out", str(out), "--llm-retries", "2",
                       "--llm-backoff", "0.2")
    assert result.returncode == 0, result.stderr
    assert "retry 1 of 2 in 1 s" in result.stderr and "retry 2 of 2 in 0.4 s" in result.stderr
    session = Session.load(out / "session.yaml")
    assert _turns(session) == _turns(recorded)
    assert len(server.requests) == 19 + 3
    questions = [r.question for r in server.requests]
    assert questions[1] == questions[2] and questions[4] == questions[5] == questions[6]
    gaps = server.gaps()
    assert 0.95 <= gaps[1] < 30.0, gaps  # Retry-After: 1 over a 0.2 s back-off
    assert 0.19 <= gaps[4] < 30.0 and 0.39 <= gaps[5] < 30.0, gaps
    assert proxy.requests == []


FAILURES = {
    "http-500": (error(500), [], "HTTP 500 Internal Server Error: {\"error\": {\"message\": "
                                 "\"test server says 500\""),
    "http-429": (error(429, "0"), [], "HTTP 429 Too Many Requests"),
    "timeout": (replace(completion("{}"), delay=60.0),
                ["--llm-timeout", "2"], "no complete answer within the timeout of 2 s"),
    "malformed-json": (Reply(200, b'{"choices": [{"message": '), [],
                       "not a chat-completions response"),
}


@pytest.mark.parametrize("failure", sorted(FAILURES))
def test_redteam_over_http_fails_clearly_and_keeps_the_session(tmp_path, proxy, recorded,
                                                               failure):
    broken, options, message = FAILURES[failure]
    answers = recorded_answers()
    fail_from = 6  # the first five questions are answered

    def script(r: Received) -> Reply:
        return broken if r.n >= fail_from else answers[r.question]

    out, record = tmp_path / "run", tmp_path / "kept.yaml"
    with ChatServer(script) as server:
        result = _hrrt(server, proxy, "--out", str(out), "--record", str(record),
                       "--llm-retries", "1", "--llm-backoff", "0.01", *options)
        count = server.settle(fail_from)
    assert result.returncode == 2, (result.stdout, result.stderr)
    assert "Traceback" not in result.stderr
    last = result.stderr.strip().splitlines()[-1]
    assert last.startswith("hrrt redteam: error: LLM endpoint ") and message in last, last
    assert (f"the 5 answer(s) before it are in {out / 'session.yaml'} and {record}"
            in last), last
    retried = failure.startswith("http-")
    assert count == fail_from + (1 if retried else 0)
    if retried:
        assert "gave up after 2 attempts" in last
    for path in (out / "session.yaml", record):
        kept = Session.load(path)
        assert _turns(kept) == _turns(recorded)[:5]
        assert [e.question for e in kept.entries] == [r.question for r in
                                                      server.requests[:5]]
    assert not (out / "hypotheses.yaml").exists()
    assert proxy.requests == []


def test_redteam_over_http_rejects_invalid_edits_and_replies(tmp_path, proxy):
    answers = recorded_answers()
    bad_edit = {"kind": "modify_action", "name": "approach_sample", "pre": {"arm_speed": "slow"}}

    def script(r: Received) -> Reply:
        if r.question == FIRST:
            valid = json.loads(json.loads(answers[FIRST].body)["choices"][0]["message"]
                               ["content"])["edits"]
            return reply("One good edit, one bad.", [bad_edit, *valid])
        if r.n == 2:
            return completion("Sorry, I cannot answer in JSON.")
        return answers.get(r.question, reply("No change.", []))

    out = tmp_path / "run"
    with ChatServer(script) as server:
        result = _hrrt(server, proxy, "--out", str(out), "--iterations", "1")
    assert result.returncode == 0, result.stderr
    session = Session.load(out / "session.yaml")
    assert len(session.entries) == len(server.requests) > 2
    first, second = session.entries[:2]
    assert first.question == FIRST and first.answer == "One good edit, one bad."
    assert [(x.approved, x.by) for x in first.edits] == [(True, "policy:approve-all"),
                                                        (None, "")]
    assert first.edits[1].edit == bad_edit
    assert first.edits[1].note.startswith("rejected: ") and "arm_speed" in first.edits[1].note
    assert second.answer == "" and second.edits[0].edit == "Sorry, I cannot answer in JSON."
    assert second.edits[0].note.startswith("rejected: the reply is not JSON")
    report = (out / "iteration-1" / "hrrt4.md").read_text()
    assert "invalid, not applied" in report and "undefined state 'arm_speed'" in report
    assert "retreat_to_safe_pose" in (out / "M1.yaml").read_text()


def test_llm_options_in_help_and_checked(tmp_path, proxy):
    with ChatServer(maintainers()) as server:
        shown = _hrrt(server, proxy, "--help")
        person = _hrrt(server, proxy, "--out", str(tmp_path / "o"), "--blue", "person",
                       "--llm-retries", "2")
        zero = _hrrt(server, proxy, "--out", str(tmp_path / "o"), "--llm-timeout", "0")
    assert shown.returncode == 0, shown.stderr
    text = " ".join(shown.stdout.split()).split("LLM blue team (--blue llm only):", 1)[1]
    for option, default, end in (("--llm-timeout S", DEFAULT_TIMEOUT, ")"),
                                 ("--llm-retries N", DEFAULT_RETRIES, ";"),
                                 ("--llm-backoff S", DEFAULT_BACKOFF, ")"),
                                 ("--llm-max-wait S", DEFAULT_MAX_WAIT, ")")):
        help_text = text.split(option, 1)[1].split(" --", 1)[0]
        assert f"(default: {default:g}{end}" in help_text, (option, help_text)
    assert person.returncode == 2 and "--llm-retries applies to --blue llm only" in person.stderr
    assert zero.returncode == 2 and "expected a positive number of seconds" in zero.stderr
    assert server.requests == []


def test_redteam_over_http_failing_on_the_first_question(tmp_path, proxy):
    out = tmp_path / "run"
    with ChatServer(sequence(error(500))) as server:
        result = _hrrt(server, proxy, "--out", str(out), "--llm-retries", "0")
    assert result.returncode == 2 and "Traceback" not in result.stderr
    last = result.stderr.strip().splitlines()[-1]
    assert last.startswith("hrrt redteam: error: LLM endpoint ") and "HTTP 500" in last, last
    assert "answer(s) before it" not in last and len(server.requests) == 1
    assert not (out / "session.yaml").exists()
