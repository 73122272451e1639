from safety_reporter.run_summary import RunRecorder


def test_records_changes_and_finishes_after_linger():
    r = RunRecorder()
    assert r.on_state(0.0, 'running', 'go', False) is not None
    assert r.on_state(0.1, 'running', 'go', False) is None
    assert r.on_report(0.1, 1, 'OK', 'All clear', {}) is not None
    assert r.on_report(0.2, 2, 'OK', 'All clear', {}) is None  # same words
    r.on_report(5.0, 3, 'WARN', 'Astronaut entered', {'human_enters_workspace': 'risk 1×5/25'})
    r.on_decision(5.0, 'abort_task', 'person present', ('human_enters_workspace',))
    r.on_state(5.1, 'paused', 'abort', False)
    r.on_state(5.5, 'mitigating', 'retreat', False)
    r.on_state(8.0, 'aborted', 'done', False)
    assert not r.finished(20.0, 1.0)  # aborted but not yet at the safe pose
    r.on_state(8.5, 'aborted', 'done', True)
    assert not r.finished(9.0, 1.0)
    assert r.finished(9.5, 1.0)
    text = r.summary('lunar_habitat', 'imetro')
    assert 'task paused in 0.10 s' in text and 'abort_task' in text and 'aborted' in text


def test_run_report_as_json_and_markdown():
    r = RunRecorder()
    r.on_state(0.0, 'running', 'go', False)
    r.on_report(5.0, 3, 'WARN', 'Astronaut | entered', {'human_enters_workspace': 'risk 1×5/25'})
    r.on_state(8.0, 'aborted', 'done', True)
    data = r.to_dict('lunar_habitat', 'imetro')
    assert data['outcome'] == 'aborted' and data['at_safe_pose']
    assert [e['kind'] for e in data['timeline']] == ['state', 'report', 'state']
    text = r.markdown('lunar_habitat', 'imetro')
    assert '**aborted**' in text and 'Astronaut / entered' in text  # pipes escaped for tables
