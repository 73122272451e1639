"""Tests of the LLM blue team on recorded chat-completions responses (no live endpoint).

The responses in data/llm/ were written by hand in the OpenAI response format (see its
README); an injected transport returns them, so no test contacts a model.
"""

import json
from pathlib import Path

import pytest

from hrrt.blueteam import ApproveAll, ReplayBlueTeam
from hrrt.dialogue import root_questions, trees_for
from hrrt.levels import findings, hrrt2, hrrt3
from hrrt.llm import LlmBlueTeam, LlmError, parse_reply
from hrrt.model import load_model
from hrrt.redteam import red_team, write_run

HERE = Path(__file__).resolve().parent
RESPONSES = HERE / "data" / "llm"
REPO = HERE.parents[2]
M0 = REPO / "models" / "hrrt" / "lunar_habitat" / "M0.yaml"
APPROACH = "unchecked_change:approach_sample:arm_moving=true:arm_moving_near_astronaut"


class Recorded:
    """A transport that answers from recorded response files and keeps the requests."""

    def __init__(self, by_question=None, default="fenced_no_edit.json"):
        self.by_question = by_question or {}
        self.default = default
        self.calls = []

    def __call__(self, url, headers, body, timeout):
        request = json.loads(body)
        self.calls.append((url, dict(headers), request, timeout))
        text = request["messages"][1]["content"]
        qid = text.split("Question [", 1)[1].split("]", 1)[0]
        name = self.by_question.get(qid, self.default)
        return (RESPONSES / name).read_bytes()


@pytest.fixture(scope="module")
def m0():
    return load_model(M0)


@pytest.fixture(scope="module")
def questions(m0):
    r2 = hrrt2(m0)
    return {q.id: q for _, _, q in root_questions(trees_for(m0), m0,
                                                  findings(m0, r2, hrrt3(m0, r2)))}


def _llm(transport, **kwargs):
    return LlmBlueTeam("http://llm.invalid/v1/", "test-model", "secret", transport=transport,
                       **kwargs)


def test_request_and_valid_edits(m0, questions):
    transport = Recorded({APPROACH: "valid_edits.json"})
    answer = _llm(transport).answer(questions[APPROACH], m0, 1)
    url, headers, request, timeout = transport.calls[0]
    assert url == "http://llm.invalid/v1/chat/completions"
    assert headers["Authorization"] == "Bearer secret"
    assert headers["Content-Type"] == "application/json"
    assert request["model"] == "test-model" and request["temperature"] == 0.0
    assert request["response_format"] == {"type": "json_object"}
    assert [m["role"] for m in request["messages"]] == ["system", "user"]
    user = request["messages"][1]["content"]
    assert "name: lunar_habitat_stowage" in user and questions[APPROACH].text in user
    assert '"pre": {"astronaut_in_workspace": false}' in user  # the candidate edit
    assert answer.member == "llm:test-model"
    assert answer.text.startswith("Yes: the arm must not start")
    assert [e.data["kind"] for e in answer.edits] == ["modify_action", "add_knowledge"]
    assert answer.rejected == ()


def test_invalid_edits_are_rejected(m0, questions):
    answer = _llm(Recorded({APPROACH: "mixed_edits.json"})).answer(questions[APPROACH], m0, 1)
    assert [e.data for e in answer.edits] == [{"kind": "add_state", "name": "slow_mode"}]
    reasons = [reason for _, reason in answer.rejected]
    assert len(reasons) == 2
    assert "undefined state 'arm_speed'" in reasons[0]
    assert "kind: expected one of" in reasons[1]


def test_fenced_and_prose_replies(m0, questions):
    question = questions[APPROACH]
    fenced = _llm(Recorded()).answer(question, m0, 1)
    assert fenced.text == "No change is needed." and fenced.edits == ()
    prose = _llm(Recorded({APPROACH: "not_json.json"})).answer(question, m0, 1)
    assert prose.edits == () and "not JSON" in prose.rejected[0][1]
    with pytest.raises(LlmError, match="not a chat-completions response"):
        _llm(Recorded({APPROACH: "error_body.json"})).answer(question, m0, 1)


def test_configuration_from_the_environment():
    with pytest.raises(LlmError, match="set HRRT_LLM_URL and HRRT_LLM_MODEL"):
        LlmBlueTeam.from_env({})
    llm = LlmBlueTeam.from_env({"HRRT_LLM_URL": "http://h/v1", "HRRT_LLM_MODEL": "m"},
                               json_mode=False)
    assert llm.url == "http://h/v1/chat/completions" and llm.api_key is None
    assert "response_format" not in llm.request_body(_dummy_question(), load_model(M0))
    with pytest.raises(LlmError, match="no model name"):
        LlmBlueTeam("http://h", "")


def _dummy_question():
    from hrrt.dialogue import Question

    return Question("q", "q", "general", "Anything?", (), (), None)


def test_parse_reply():
    assert parse_reply('{"answer": " a  b ", "edits": []}') == {"answer": "a b", "edits": []}
    with pytest.raises(LlmError, match="not a JSON object"):
        parse_reply("[1, 2]")
    with pytest.raises(LlmError, match="'edits' is not a list"):
        parse_reply('{"answer": "x", "edits": {}}')


def test_red_team_with_recorded_llm_and_its_replay(m0, tmp_path):
    transport = Recorded({APPROACH: "valid_edits.json"})
    run = red_team(m0, _llm(transport), ApproveAll(), iterations=3)
    assert [len(h.history) for h in run.hypotheses] == [0, 2]
    assert run.stop_reason == "saturation"
    entry = run.hypotheses[1].history[0]
    assert (entry.member, entry.approved_by, entry.question) == (
        "llm:test-model", "policy:approve-all", APPROACH)
    write_run(run, tmp_path / "llm")
    replay = ReplayBlueTeam.from_file(tmp_path / "llm" / "session.yaml")
    from hrrt.blueteam import RecordedApproval

    again = red_team(m0, replay, RecordedApproval(), iterations=3)
    write_run(again, tmp_path / "replay")
    for name in ("M0.yaml", "M1.yaml", "M1.domain.pddl", "changelog.md"):
        assert (tmp_path / "llm" / name).read_bytes() == (tmp_path / "replay" / name).read_bytes()
