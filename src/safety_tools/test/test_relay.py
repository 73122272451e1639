"""Core tests of the fault-injection relay: seeded fates, order, bounds, flood pacing."""
from pathlib import Path

import pytest

from safety_common.parameters import defaults, load_node_config
from safety_tools.parameters import RELAY_NODE_NAME, RELAY_PARAMETERS
from safety_tools.relay import FloodClock, RelayConfig, RelaySchedule

CONFIG = Path(__file__).resolve().parents[1] / 'config' / 'relay.yaml'


def run(config, count=2000, period=0.001, horizon=5.0):
    """Offer `count` messages `period` apart; return [(index, release time)] as released."""
    schedule = RelaySchedule(config)
    released, t = [], 0.0
    for i in range(count):
        schedule.offer(i, t)
        released += [(item, t) for item in schedule.due(t)]
        t += period
    while t < count * period + horizon:
        released += [(item, t) for item in schedule.due(t)]
        t += period
    return schedule, released


def test_config_file_mirrors_the_declared_defaults():
    assert load_node_config(CONFIG, RELAY_NODE_NAME) == defaults(RELAY_PARAMETERS)


def test_the_same_seed_gives_the_same_fates_and_another_seed_others():
    config = RelayConfig(delay_min=0.0, delay_max=0.5, loss=0.3, seed=7)
    one, two = RelaySchedule(config), RelaySchedule(config)
    fates = [one.fate() for _ in range(500)]
    assert fates == [two.fate() for _ in range(500)]
    assert None in fates and len(set(fates)) > 300  # some dropped, delays spread
    other = RelaySchedule(RelayConfig(delay_min=0.0, delay_max=0.5, loss=0.3, seed=8))
    assert fates != [other.fate() for _ in range(500)]


def test_a_fate_depends_on_the_position_in_the_stream_not_on_timing():
    config = RelayConfig(delay_min=0.1, delay_max=0.4, loss=0.25, seed=3)
    _, fast = run(config, count=300, period=0.001)
    _, slow = run(config, count=300, period=0.05)
    assert [i for i, _ in fast] == [i for i, _ in slow]


@pytest.mark.parametrize('loss', [0.0, 0.1, 0.25, 0.5])
def test_loss_rate_matches_the_probability(loss):
    schedule, released = run(RelayConfig(loss=loss, seed=1), count=4000)
    assert schedule.stats.dropped + len(released) == 4000
    assert schedule.stats.dropped / 4000 == pytest.approx(loss, abs=0.03)


@pytest.mark.parametrize('delay_min, delay_max', [(0.0, 0.0), (0.1, 0.1), (0.0, 0.5), (0.2, 0.5)])
def test_delays_stay_in_range_and_keep_the_order(delay_min, delay_max):
    config = RelayConfig(delay_min=delay_min, delay_max=delay_max, seed=2)
    _, released = run(config, count=1000, period=0.002)
    assert len(released) == 1000
    assert [i for i, _ in released] == sorted(i for i, _ in released)  # FIFO
    delays = [t - i * 0.002 for i, t in released]
    # order is kept by releasing late (behind a slower one), never early; due() runs every 2 ms
    assert min(delays) >= delay_min - 1e-9
    if delay_min == delay_max:
        assert max(delays) <= delay_max + 0.002 + 1e-9


def test_reorder_lets_a_short_delay_overtake_and_stays_within_range():
    config = RelayConfig(delay_min=0.0, delay_max=0.5, seed=4, reorder=True)
    _, released = run(config, count=1000, period=0.002)
    order = [i for i, _ in released]
    assert order != sorted(order) and sorted(order) == list(range(1000))
    delays = [t - i * 0.002 for i, t in released]
    assert min(delays) >= 0.0 and max(delays) <= 0.5 + 0.002 + 1e-9


def test_pending_messages_are_bounded_and_the_overflow_counted():
    schedule = RelaySchedule(RelayConfig(delay_min=1.0, delay_max=1.0, max_pending=50))
    for i in range(200):
        schedule.offer(i, 0.0)
    assert schedule.pending == 50 and schedule.stats.overflowed == 150
    assert schedule.due(1.0) == list(range(50))


def test_reconfigure_applies_to_new_messages_and_clear_forgets_waiting_ones():
    schedule = RelaySchedule(RelayConfig(delay_min=0.5, delay_max=0.5))
    schedule.offer('slow', 0.0)
    schedule.reconfigure(RelayConfig(loss=1.0))
    assert not schedule.offer('lost', 0.1)
    assert schedule.due(0.5) == ['slow']
    schedule.offer('later', 0.6)
    assert schedule.stats.dropped == 2
    schedule.reconfigure(RelayConfig(delay_min=1.0, delay_max=1.0))
    schedule.offer('waiting', 1.0)
    assert schedule.clear() == 1 and schedule.due(10.0) == []


@pytest.mark.parametrize('bad', [dict(delay_min=0.3, delay_max=0.2), dict(delay_max=2.5),
                                 dict(loss=1.5), dict(loss=float('nan')), dict(max_pending=0),
                                 dict(delay_min=-0.1)])
def test_invalid_configurations_are_refused(bad):
    with pytest.raises(ValueError):
        RelayConfig(**bad)


def test_flood_clock_keeps_the_rate_in_bursts_and_drops_a_long_backlog():
    clock = FloodClock(1000.0, start=0.0, max_burst=100)
    sent = sum(clock.due(t * 0.002) for t in range(1, 5001))  # 10 s asked every 2 ms
    assert sent == 10000
    late = FloodClock(1000.0, start=0.0, max_burst=100)
    assert late.due(0.0005) == 0 and late.due(0.05) == 50
    assert late.due(5.0) == 100  # 4.9 s late: a burst, not 4900 at once
    assert late.due(5.001) == 1
    assert FloodClock(0.0, 0.0).due(100.0) == 0
    with pytest.raises(ValueError):
        FloodClock(-1.0, 0.0)
