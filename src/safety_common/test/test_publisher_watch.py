import pytest

from safety_common.parameters import ParameterError
from safety_common.publisher_watch import (PUBLISHER, SERVER, ChannelWatch, Endpoint,
                                           PublisherWatch, arrival_time, channel_watches,
                                           graph_problems, impostor_summary, is_allowed,
                                           parse_allowed)

MITIGATOR = Endpoint('risk_mitigator', '/', (1, 2, 3))
COPY = Endpoint('risk_mitigator', '/', (9, 9, 9))
ROGUE = Endpoint('rogue', '/', (4, 5, 6))


@pytest.fixture
def watch():
    return ChannelWatch('mitigation_decision', ('risk_mitigator',), clear_after=1.0)


@pytest.mark.parametrize('values, fragment', [
    ([], 'at least one'),
    ('risk_mitigator', 'must be a list'),
    (['risk_mitigator', ''], 'invalid node name'),
    ([' risk_mitigator'], 'invalid node name'),
    (['*', 'risk_mitigator'], 'cannot be combined'),
])
def test_parse_allowed_names_the_bad_entry(values, fragment):
    with pytest.raises(ValueError, match=fragment):
        parse_allowed('decision_publishers', values)


@pytest.mark.parametrize('entry, endpoint, allowed', [
    ('risk_mitigator', Endpoint('risk_mitigator', '/robot1'), True),
    ('/robot1/risk_mitigator', Endpoint('risk_mitigator', '/robot1'), True),
    ('/robot1/risk_mitigator', Endpoint('risk_mitigator', '/'), False),
    ('relay_*', Endpoint('relay_decisions'), True),
    ('risk_mitigator', Endpoint('risk_mitigator_2'), False),
])
def test_is_allowed_matches_names_and_fully_qualified_names(entry, endpoint, allowed):
    assert is_allowed((entry,), endpoint) is allowed


def test_the_allowed_publisher_alone_is_no_problem():
    assert graph_problems('mitigation_decision', 'publisher', ('risk_mitigator',),
                          [MITIGATOR]) == []


def test_an_unexpected_publisher_is_named_with_its_gid():
    problems = graph_problems('mitigation_decision', 'publisher', ('risk_mitigator',),
                              [MITIGATOR, ROGUE])
    assert len(problems) == 1
    assert '/rogue [gid 040506] is not an allowed publisher of mitigation_decision' in problems[0]


def test_a_copied_name_is_given_away_by_the_count():
    problems = graph_problems('mitigation_decision', 'publisher', ('risk_mitigator',),
                              [MITIGATOR, COPY])
    assert len(problems) == 1
    assert '2 publishers of mitigation_decision call themselves /risk_mitigator' in problems[0]
    assert '010203' in problems[0] and '090909' in problems[0]


def test_a_second_server_is_a_problem_even_under_an_allowed_name():
    allowed = ('auto_operator', 'hrrt_operator')
    one = [Endpoint('auto_operator')]
    assert graph_problems('operator_request', SERVER, allowed, one, count=1) == []
    problems = graph_problems('operator_request', SERVER, allowed,
                              one + [Endpoint('hrrt_operator')], count=2)
    assert problems == ['2 servers of operator_request (/auto_operator, /hrrt_operator): a '
                        'request would go to any one of them']
    # two nodes of one name are listed once, but the graph counts both servers
    assert '2 servers' in graph_problems('operator_request', SERVER, allowed, one, count=2)[0]
    assert 'not an allowed server' in graph_problems('operator_request', SERVER, allowed,
                                                     [Endpoint('mallory')], count=1)[0]


def test_the_wildcard_switches_the_watch_off():
    off = ChannelWatch('mitigation_decision', ('*',))
    off.on_graph([MITIGATOR, ROGUE], 0.0)
    assert not off.enabled and not off.on_message(5, 0.0) and not off.on_message(1, 0.1)
    assert off.problem == ''


def test_the_graph_problem_lasts_as_long_as_the_impostor(watch):
    watch.on_graph([MITIGATOR], 0.0)
    assert watch.problem == ''
    watch.on_graph([MITIGATOR, ROGUE], 0.25)
    assert '/rogue' in watch.problem and watch.on_message(None, 0.3)
    watch.on_graph([MITIGATOR], 0.5)
    assert watch.problem == '' and not watch.on_message(None, 0.6)


def test_a_rising_sequence_with_gaps_is_one_publisher(watch):
    watch.on_graph([MITIGATOR], 0.0)
    assert not any(watch.on_message(seq, 0.1 * seq) for seq in (3, 4, 7, 8, 20))


def test_interleaving_publishers_make_the_sequence_go_back(watch):
    watch.on_graph([MITIGATOR], 0.0)
    assert not watch.on_message(500, 0.1)
    assert watch.on_message(1, 0.11)  # the impostor's first message, before the graph shows it
    assert 'sequence of mitigation_decision goes back' in watch.problem
    words = watch.problem
    assert watch.on_message(501, 0.12)
    assert watch.on_message(2, 0.13)
    assert watch.problem == words  # the same words: a report changes only with the problems
    # the graph still shows the one allowed publisher: the impostor never got listed
    watch.on_graph([MITIGATOR], 0.25)
    assert watch.problem
    # once it stopped, the watch forgives after clear_after without a step back
    assert watch.on_message(502, 0.5)
    assert not watch.on_message(503, 1.2) and watch.problem == ''


def test_a_restart_of_the_allowed_node_is_no_impostor(watch):
    watch.on_graph([MITIGATOR], 0.0)
    watch.on_message(300, 0.1)  # then killed: silent for longer than clear_after
    restarted = Endpoint('risk_mitigator', '/', (7, 7, 7))
    watch.on_graph([restarted], 3.0)  # the new writer shows up in the graph
    assert not watch.on_message(1, 3.1)  # its first message: explained by the new endpoint
    assert not watch.on_message(2, 3.2)


def test_a_quick_restart_is_suspect_until_one_writer_only_spoke_for_a_while(watch):
    watch.on_graph([MITIGATOR], 0.0)
    watch.on_message(300, 2.9)  # then restarted at once: its last message is recent
    assert watch.on_message(1, 3.0)  # a new writer from 1: a step back, like an impostor's
    watch.on_graph([Endpoint('risk_mitigator', '/', (7, 7, 7))], 3.2)
    assert watch.on_message(2, 3.5)
    assert not watch.on_message(3, 4.0) and watch.problem == ''  # one writer for 1 s


def test_a_new_endpoint_does_not_excuse_interleaving(watch):
    watch.on_graph([MITIGATOR], 0.0)
    watch.on_message(300, 2.95)
    watch.on_message(1, 3.0)
    watch.on_message(301, 3.05)
    watch.on_message(2, 3.1)
    watch.on_graph([MITIGATOR, Endpoint('risk_mitigator', '/', (7, 7, 7))], 3.2)
    assert 'goes back' in watch.problem
    for k in range(10):  # both go on: their tracks stay alive, whatever the time
        assert watch.on_message(302 + k, 3.3 + 0.2 * k) and watch.on_message(3 + k, 3.4 + 0.2 * k)
    watch.on_graph([MITIGATOR], 5.5)  # the copy left ...
    assert watch.on_message(312, 5.6)
    assert not watch.on_message(313, 6.5)  # ... and its track expired


def test_the_first_graph_does_not_explain_a_step_back():
    watch = ChannelWatch('hazards', ('hazard_detector',))
    watch.on_graph([Endpoint('hazard_detector', '/', (1,))], 0.0)
    watch.on_message(10, 0.5)
    assert watch.on_message(3, 0.6)  # the endpoint was there from the start: no restart
    watch.on_graph([Endpoint('hazard_detector', '/', (1,))], 0.75)
    assert watch.problem


def test_two_of_a_name_in_the_first_graph_get_the_ghost_window_from_then():
    watch = ChannelWatch('mitigation_decision', ('risk_mitigator',))
    watch.on_graph([MITIGATOR, COPY], 100.0)  # e.g. this node restarted beside a ghost
    assert watch.problem == ''
    watch.on_graph([MITIGATOR, COPY], 130.0)
    assert 'call themselves /risk_mitigator' in watch.problem


def test_a_restarted_node_is_listed_twice_for_a_while_and_its_ghost_is_no_impostor(watch):
    watch.on_graph([MITIGATOR], 0.0)
    watch.on_message(300, 0.1)
    restarted = Endpoint('risk_mitigator', '/', (7, 7, 7))
    watch.on_graph([MITIGATOR, restarted], 5.0)  # the killed one's lease has not ended
    assert watch.problem == ''
    assert not watch.on_message(1, 5.1) and not watch.on_message(2, 5.2)
    watch.on_graph([MITIGATOR, restarted], 34.9)
    assert watch.problem == ''
    watch.on_graph([MITIGATOR, restarted], 35.0)  # longer than any lease: two live ones
    assert 'call themselves /risk_mitigator' in watch.problem


def test_a_copied_name_that_speaks_is_caught_although_it_is_new(watch):
    watch.on_graph([MITIGATOR], 0.0)
    watch.on_graph([MITIGATOR, COPY], 5.0)
    watch.on_message(300, 5.05)
    assert watch.on_message(1, 5.1)  # its first message already goes back
    assert watch.on_message(301, 5.12) and watch.on_message(2, 5.14)
    assert 'goes back' in watch.problem
    assert '2 publishers of mitigation_decision call themselves /risk_mitigator' in watch.problem


def test_publisher_watch_collects_problems_and_says_when_they_change():
    decisions = ChannelWatch('mitigation_decision', ('risk_mitigator',))
    commands = ChannelWatch('joint_command', ('task_executor',))
    watch = PublisherWatch([decisions, commands])
    assert watch.enabled and watch.text() == '' and not watch.changed()
    commands.on_graph([Endpoint('task_executor'), Endpoint('rogue_commander')], 0.0)
    assert [c for c, _ in watch.problems()] == ['joint_command']
    assert watch.changed() and not watch.changed()
    assert 'rogue_commander' in watch.text()
    commands.on_graph([Endpoint('task_executor')], 0.3)
    assert watch.changed() and watch.text() == ''


def test_impostor_summary_names_the_problem_and_the_limit():
    summary, request = impostor_summary('/rogue is not an allowed publisher of hazards')
    assert summary.startswith('Impostor on the safety graph: /rogue')
    assert 'SROS2' in request


def test_channel_watch_rejects_an_unknown_kind():
    with pytest.raises(ValueError, match='kind must be'):
        ChannelWatch('hazards', ('hazard_detector',), kind='client')


def test_channel_watches_builds_one_watch_per_parameter_and_names_bad_values():
    table = {'decision_publishers': ('mitigation_decision', PUBLISHER),
             'operator_servers': ('operator_request', SERVER)}
    watches = channel_watches('task_executor', {'decision_publishers': ['risk_mitigator'],
                                                'operator_servers': ['*']}, table)
    assert [(w.channel, w.kind, w.enabled) for w in watches] == [
        ('mitigation_decision', PUBLISHER, True), ('operator_request', SERVER, False)]
    with pytest.raises(ParameterError, match='task_executor: invalid parameters: '
                                             'operator_servers: .*cannot be combined'):
        channel_watches('task_executor', {'decision_publishers': ['risk_mitigator'],
                                          'operator_servers': ['*', 'x']}, table)


def test_an_endpoint_without_its_node_name_yet_gets_a_grace():
    watch = ChannelWatch('mitigation_decision', ('risk_mitigator',))
    unnamed = Endpoint('_NODE_NAME_UNKNOWN_', '_NODE_NAMESPACE_UNKNOWN_', (5, 5))
    watch.on_graph([unnamed], 0.0)  # discovered before its node's name arrived
    assert watch.problem == ''
    watch.on_graph([MITIGATOR], 0.25)  # now named
    assert watch.problem == ''
    watch.on_graph([MITIGATOR, unnamed], 0.5)
    watch.on_graph([MITIGATOR, unnamed], 2.4)
    assert watch.problem == ''
    watch.on_graph([MITIGATOR, unnamed], 2.5)  # it never says who it is
    assert 'a node that does not say its name [gid 0505]' in watch.problem


def test_the_real_writer_below_an_impostor_that_left_is_not_suspect(watch):
    watch.on_graph([MITIGATOR], 0.0)
    watch.on_message(100, 0.0)
    t = 0.0
    for k in range(1, 300):  # an impostor at 50 Hz overtakes the real writer's 10 Hz numbers
        t = k * 0.02
        assert watch.on_message(k, t)
        if k % 5 == 0:
            assert watch.on_message(100 + k // 5, t + 0.001)
    # it left: the real writer's numbers (160 ...) stay below the impostor's last (299)
    assert watch.on_message(161, t + 0.1)
    assert not watch.on_message(162 + 10, t + 1.2)  # its track expired, the jump is old
    assert not watch.on_message(173, t + 1.3) and watch.problem == ''


def test_a_stalled_executor_still_sees_the_impostors_first_message(watch):
    watch.on_graph([MITIGATOR], 0.0)
    for k in range(16):  # the real writer at 15 Hz until 1.0 s
        assert not watch.on_message(400 + k, k / 15)
    # the node's executor stalls for 2 s; its graph check runs first when it resumes, then the
    # queued impostor's first message, which arrived 50 ms after the real writer's last
    watch.on_graph([MITIGATOR], 3.0)
    assert watch.on_message(1, 1.05)
    assert 'goes back' in watch.problem
    # the real writer's queued messages continue its track; the impostor's second goes back
    assert watch.on_message(416, 1.07) and watch.on_message(2, 1.1)


def test_a_late_taken_message_does_not_turn_the_watch_back(watch):
    watch.on_graph([MITIGATOR], 0.0)
    watch.on_message(500, 0.1)
    watch.on_message(1, 0.11)  # a step back
    watch.on_graph([MITIGATOR], 2.0)
    assert watch.problem == ''  # one writer (the impostor's track expired) for clear_after
    assert not watch.on_message(501, 1.95)  # arrived before that check, taken after it


@pytest.mark.parametrize('info, expected', [
    ({'received_timestamp': 99_500_000_000}, 9.5),  # waited 0.5 s in the queue
    ({'received_timestamp': 0}, 10.0),  # not filled in by the middleware
    ({}, 10.0),
    (None, 10.0),
    ({'received_timestamp': 101_000_000_000}, 10.0),  # from the future: not believed
    ({'received_timestamp': 80_000_000_000}, 10.0),  # 20 s back: not believed
])
def test_arrival_time_takes_off_the_time_a_message_waited(info, expected):
    assert arrival_time(info, now=10.0, wall_ns=100_000_000_000) == pytest.approx(expected)


def test_a_killed_nodes_writer_that_lost_its_name_is_still_that_node(watch):
    """Fast DDS lists a killed node's writer until its lease ends, at times without its name."""
    from safety_common.publisher_watch import UNKNOWN_NODE

    watch.on_graph([MITIGATOR], 0.0)
    restarted = Endpoint('risk_mitigator', '/', (7, 7, 7))
    nameless = Endpoint(UNKNOWN_NODE, '/', MITIGATOR.gid)
    for now in (5.0, 8.0, 12.0, 20.0):  # past the unknown-name grace, within the ghost window
        watch.on_graph([nameless, restarted], now)
        assert watch.problem == '', now
    watch.on_graph([restarted], 25.0)  # the lease ended
    assert watch.problem == ''
    stranger = Endpoint(UNKNOWN_NODE, '/', (8, 8, 8))  # a writer never seen with a name
    watch.on_graph([restarted, stranger], 26.0)
    watch.on_graph([restarted, stranger], 30.0)
    assert 'a node that does not say its name' in watch.problem
