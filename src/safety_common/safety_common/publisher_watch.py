"""Notice an impostor on a safety-critical topic or service: who publishes, and in what order.

Why: the PyPI ROS wheels have no DDS Security, so any process on the ROS domain can publish
decisions, hazards or joint commands, or answer the operator service, and the graph would take
its messages as the real node's. Each safety-critical subscriber (and the client of the
operator service) is told which nodes may publish to it (a read-only parameter, so that an
impostor cannot widen the list through the node's parameter service) and watches two things:

1. The graph. Every `GRAPH_PERIOD` wall seconds the node lists the topic's publishers (node
   name, namespace, endpoint GID) or the service's servers. A publisher whose node is not on
   the list is an impostor. Node names are self-declared, so an impostor may copy an allowed
   one: then the count gives it away, two publishers under one node name (a service: more
   than one server at all, since each request goes to only one of them). A node killed and
   started again is listed twice until its DDS lease ends: for `ghost_window` after a new
   endpoint of a name appeared, the older ones count as its dead predecessor, and a copy
   that speaks meanwhile is given away by the sequence numbers.
2. The messages. rclpy's message info carries no publisher GID, but it does carry the DDS
   writer's `publication_sequence_number`, which rises with every message of one writer. Two
   writers interleaving make it go back; the first message of an impostor goes back already
   (its writer starts at 1), often before the graph has shown it. The watch follows each
   writer the numbers show (a number continues the track just below it) and forgets a track
   silent for `clear_after`, so the real writer's numbers, below an impostor's that has left,
   are not taken for a second writer. After a step back the channel stays suspect until
   one writer only has spoken for `clear_after`. A node that restarts (a new writer from 1)
   steps back only if it speaks again within `clear_after` of its last message; a restart
   after a crash (respawned seconds later) finds its old track expired and is no step back.
   Silence is measured between the messages' arrivals in the process (the DDS reception
   time), not between their callbacks: a node whose executor stalled takes the queued
   messages later, and the real writer's track must not expire just before an impostor's
   first message is taken.

While a channel is suspect every message on it is suspect too: its messages cannot be told
apart from the impostor's. The nodes fail safe on that (the executor holds, the mitigator
decides a hold, the simulator refuses joint commands, the reporter reports ERROR and keeps the
suspect decisions out of the run's timeline) until the impostor is gone.

The limit: this detects impostors, it does not authenticate. It sees what the graph and the
sequence numbers show: a process that starts before the real node and takes its place, or a
publisher that speaks only while the real one is silent and copies its name, can pass; nor
does it stop anyone from publishing. Where the DDS has security, SROS2 (signed permissions,
authenticated and encrypted participants) is the answer; this watch is the check that works
without it.

The core below is ROS-free and takes wall time from its caller; `RosPublisherWatch`, at the
end, is the thin rclpy adapter (rclpy is imported only there).
"""
from __future__ import annotations

import fnmatch
import time
from dataclasses import dataclass, field
from typing import Callable, Iterable, Mapping, Sequence

WILDCARD = '*'  # a list of just this: anyone may publish, nothing is watched
GRAPH_PERIOD = 0.25  # wall s between graph checks
# wall s: a writer silent this long is forgotten; a step back is forgiven once one writer only
# has spoken this long
CLEAR_AFTER = 1.0
# the graph knows an endpoint a moment before the node that owns it (rmw's discovery info comes
# separately): until then it shows this name, and only one that keeps it this long is suspect
UNKNOWN_NODE = '_NODE_NAME_UNKNOWN_'
UNKNOWN_GRACE = 2.0  # wall s
GHOST_WINDOW = 30.0  # wall s a restarted node's predecessor may linger (beyond the DDS lease)
PUBLISHER, SERVER = 'publisher', 'server'


def parse_allowed(name: str, values: Sequence[str]) -> tuple[str, ...]:
    """Return the allowed node names of parameter `name`; raise ValueError naming a bad entry.

    An entry is a node name (`risk_mitigator`, any namespace), a fully qualified one
    (`/robot1/risk_mitigator`) or an fnmatch pattern of either; `['*']` alone switches the
    watch off.
    """
    if isinstance(values, (str, bytes)):
        raise ValueError(f'{name} must be a list of node names, got {values!r}')
    entries = tuple(values)
    if not entries:
        raise ValueError(f'{name} must name at least one node (or be [{WILDCARD!r}])')
    for entry in entries:
        if not isinstance(entry, str) or not entry.strip() or entry != entry.strip():
            raise ValueError(f'{name} has an invalid node name {entry!r}')
    if WILDCARD in entries and len(entries) > 1:
        raise ValueError(f'{name}: {WILDCARD!r} allows every node; it cannot be combined with '
                         f'names, got {list(entries)}')
    return entries


@dataclass(frozen=True)
class Endpoint:
    """A publisher or server as the graph shows it: its node and, for topics, its GID."""

    node: str
    namespace: str = '/'
    gid: tuple[int, ...] = ()

    @property
    def fqn(self) -> str:
        """Return the fully qualified node name."""
        return f'{self.namespace.rstrip("/")}/{self.node}'

    def describe(self) -> str:
        """Return the node name, and the GID when known: what a report can name."""
        if self.node == UNKNOWN_NODE:
            return f'a node that does not say its name [gid {self._gid_hex()}]'
        if not self.gid:
            return self.fqn
        return f'{self.fqn} [gid {self._gid_hex()}]'

    def _gid_hex(self) -> str:
        return ''.join(f'{b:02x}' for b in self.gid) or 'unknown'


def is_allowed(allowed: Sequence[str], endpoint: Endpoint) -> bool:
    """Return whether `endpoint`'s node matches an entry of `allowed`."""
    for entry in allowed:
        target = endpoint.fqn if entry.startswith('/') else endpoint.node
        if fnmatch.fnmatchcase(target, entry):
            return True
    return False


def graph_problems(channel: str, kind: str, allowed: Sequence[str],
                   endpoints: Iterable[Endpoint], count: int | None = None) -> list[str]:
    """Return what is wrong with the publishers (servers) of `channel` ([] when nothing is).

    `count` is how many servers the graph counts, for a service (its servers' nodes are
    found by name, so two nodes of one name are listed once).
    """
    endpoints = list(endpoints)
    problems = [f'{e.describe()} is not an allowed {kind} of {channel} (allowed: '
                f'{", ".join(allowed)})' for e in endpoints if not is_allowed(allowed, e)]
    if kind == SERVER:
        servers = max(count if count is not None else 0, len(endpoints))
        if servers > 1:
            names = ', '.join(sorted({e.fqn for e in endpoints})) or 'unnamed'
            problems.append(f'{servers} servers of {channel} ({names}): a request would go to '
                            'any one of them')
        return problems
    by_name: dict[str, list[Endpoint]] = {}
    for e in endpoints:
        by_name.setdefault(e.fqn, []).append(e)
    for fqn, same in sorted(by_name.items()):
        if len(same) > 1 and is_allowed(allowed, same[0]):
            problems.append(f'{len(same)} {kind}s of {channel} call themselves {fqn} '
                            f'({", ".join(e.describe() for e in same)}): node names are '
                            'self-declared, all but one are impostors')
    return problems


@dataclass
class ChannelWatch:
    """Watch one topic's publishers (or one service's servers) and its sequence numbers.

    Times are wall seconds of one monotonic clock, given by the caller.
    """

    channel: str
    allowed: tuple[str, ...]
    kind: str = PUBLISHER
    clear_after: float = CLEAR_AFTER
    ghost_window: float = GHOST_WINDOW
    graph_problem: str = ''
    sequence_problem: str = ''
    # the writers the sequence numbers show: [last number, wall time it came]
    _tracks: list[list] = field(default_factory=list)
    _last_jump: float | None = None  # time of the last step back
    _latest: float = float('-inf')  # the latest time given
    _first_seen: dict[tuple, float] = field(default_factory=dict)  # allowed endpoint -> time
    _unknown_since: dict[tuple, float] = field(default_factory=dict)  # gid -> time
    _named: dict[tuple, Endpoint] = field(default_factory=dict)  # gid -> as it was named
    _ghost_note: str = ''

    def __post_init__(self):
        if self.kind not in (PUBLISHER, SERVER):
            raise ValueError(f'kind must be {PUBLISHER!r} or {SERVER!r}, got {self.kind!r}')
        self.allowed = parse_allowed(f'{self.channel} {self.kind}s', self.allowed)

    @property
    def enabled(self) -> bool:
        """Return whether anything is watched (the list is not just the wildcard)."""
        return self.allowed != (WILDCARD,)

    @property
    def problem(self) -> str:
        """Return why the channel is suspect now ('' when it is not)."""
        return '; '.join(p for p in (self.graph_problem, self.sequence_problem,
                                     self._ghost_note if self.sequence_problem else '') if p)

    def on_graph(self, endpoints: Iterable[Endpoint], now: float,
                 count: int | None = None) -> None:
        """Take the graph's current publishers (servers) of the channel, seen at `now`."""
        if not self.enabled:
            return
        # a writer keeps its GID for life: one that was named and now is not is the same
        # writer, typically a killed node's, listed until its DDS lease ends, without its name
        endpoints = list(endpoints)
        present = {e.gid for e in endpoints}
        self._named = {g: e for g, e in self._named.items() if g in present}
        self._named.update({e.gid: e for e in endpoints if e.node != UNKNOWN_NODE and e.gid})
        endpoints = [self._named.get(e.gid, e) if e.node == UNKNOWN_NODE else e
                     for e in endpoints]
        unknown = {e.gid for e in endpoints if e.node == UNKNOWN_NODE}
        self._unknown_since = {g: self._unknown_since.get(g, now) for g in unknown}
        endpoints = [e for e in endpoints if e.node != UNKNOWN_NODE
                     or now - self._unknown_since[e.gid] >= UNKNOWN_GRACE]
        keys = {(e.fqn, e.gid) for e in endpoints if is_allowed(self.allowed, e)}
        self._first_seen = {k: self._first_seen.get(k, now) for k in keys}
        problems = graph_problems(self.channel, self.kind, self.allowed,
                                  self._without_ghosts(endpoints, now), count)
        self.graph_problem = '; '.join(problems)
        # the copies taken for a restart's ghost: named when the sequence says one speaks
        self._ghost_note = '; '.join(p for p in graph_problems(
            self.channel, self.kind, self.allowed, endpoints, count) if p not in problems)
        self._resolve(now)

    def _without_ghosts(self, endpoints: list[Endpoint], now: float) -> list[Endpoint]:
        """Drop the older endpoints of a name whose newest one appeared within ghost_window.

        A killed node's endpoints stay in the graph until its DDS lease runs out (Fast DDS:
        20 s), so a restarted node is listed twice for a while. The ghost sends nothing; a
        live copy that speaks makes the sequence go back, and one that stays silent longer
        than the lease is counted.
        """
        if self.kind != PUBLISHER:
            return endpoints
        by_name: dict[str, list[Endpoint]] = {}
        for e in endpoints:
            if is_allowed(self.allowed, e):
                by_name.setdefault(e.fqn, []).append(e)
        ghosts = set()
        for same in by_name.values():
            if len(same) < 2:
                continue
            # the first graph's endpoints are of unknown age: the window runs from then
            seen = sorted(same, key=lambda e: self._first_seen[(e.fqn, e.gid)])
            if now - self._first_seen[(seen[-1].fqn, seen[-1].gid)] < self.ghost_window:
                ghosts.update((e.fqn, e.gid) for e in seen[:-1])
        return [e for e in endpoints if (e.fqn, e.gid) not in ghosts]

    def on_message(self, sequence: int | None, now: float) -> bool:
        """Take a message's publication sequence number (None: unknown); return if suspect.

        `now` is when the message reached the process, which may be before a graph check
        that came in between (a stalled executor takes queued messages late).
        """
        if not self.enabled:
            return False
        if sequence is not None:
            # only message times expire tracks: a writer is silent when no message of it came
            self._expire_tracks(now)
            # each writer's numbers rise: a number goes on the track just below it, and one
            # below every live track is a writer more, a step back
            below = [track for track in self._tracks if track[0] < sequence]
            if below:
                self._tracks.remove(max(below, key=lambda track: track[0]))
            elif self._tracks:
                self._last_jump = max(now, self._latest)  # suspect from when it is known
            self._tracks.append([sequence, now])
        self._resolve(now)
        return bool(self.problem)

    def _expire_tracks(self, now: float) -> None:
        """Forget the writers silent for clear_after (gone, or restarted as a new one)."""
        self._tracks = self._live_tracks(now)

    def _live_tracks(self, now: float) -> list[list]:
        """The writers that spoke within clear_after of `now`."""
        return [track for track in self._tracks if now - track[1] <= self.clear_after]

    def _resolve(self, now: float) -> None:
        """Decide from the tracks and the last step back whether a second writer is there."""
        self._latest = max(self._latest, now)  # a late-taken message does not turn time back
        now = self._latest
        last = self._last_jump
        if last is None:
            return
        # suspect from a step back until one writer only has spoken for clear_after: two
        # interleaving keep two tracks alive, a writer that left lets its track expire
        settled = len(self._live_tracks(now)) <= 1 and now - last >= self.clear_after
        self.sequence_problem = '' if settled else (
            # the same words each time: a report changes when the problems do, not per message
            f'the publication sequence of {self.channel} goes back: a second publisher is '
            'interleaving')


class PublisherWatch:
    """The channels one node watches; their problems, and whether they changed."""

    def __init__(self, channels: Iterable[ChannelWatch]):
        self.channels = {c.channel: c for c in channels}
        self._reported = ''

    @property
    def enabled(self) -> bool:
        """Return whether any channel is watched."""
        return any(c.enabled for c in self.channels.values())

    def problems(self) -> list[tuple[str, str]]:
        """Return (channel, problem) for every suspect channel."""
        return [(name, c.problem) for name, c in self.channels.items() if c.problem]

    def text(self) -> str:
        """Return the problems in one line ('' when there are none)."""
        return '; '.join(p for _, p in self.problems())

    def changed(self) -> bool:
        """Return whether the problems differ from the last call's (for logging)."""
        now = self.text()
        if now == self._reported:
            return False
        self._reported = now
        return True


def impostor_summary(problems: str) -> tuple[str, str]:
    """Return the summary and the operator request of an ERROR report about `problems`."""
    return (f'Impostor on the safety graph: {problems}. The robot holds still; the suspect '
            'messages are not acted on.',
            'Find and stop the process named above (ros2 node list, ros2 topic info -v); the '
            'robot resumes on a fresh, safe assessment once it is gone. This check detects, it '
            'does not authenticate: use SROS2 where the DDS has security.')


def channel_watches(node_name: str, params: Mapping[str, Sequence[str]],
                    channels: Mapping[str, tuple[str, str]]) -> list[ChannelWatch]:
    """Return a ChannelWatch per parameter of `channels` (parameter -> (channel, kind)).

    Raises ParameterError naming the node and the bad value.
    """
    from safety_common.parameters import ParameterError

    out, reasons = [], []
    for param, (channel, kind) in channels.items():
        try:
            out.append(ChannelWatch(channel, parse_allowed(param, params[param]), kind))
        except (KeyError, ValueError) as e:
            reasons.append(str(e) if isinstance(e, ValueError) else f'no parameter {param}')
    if reasons:
        raise ParameterError(f'{node_name}: invalid parameters: ' + '; '.join(reasons))
    return out


MAX_QUEUE_DELAY = 10.0  # wall s; a reception time further back is not believed


def arrival_time(info: Mapping | None, now: float | None = None,
                 wall_ns: int | None = None) -> float:
    """Return on the monotonic clock when a message reached the process (its DDS reception).

    `info` is rclpy's message info; its `received_timestamp` is on the system clock, so the
    time the message waited in the queue is taken on that clock and subtracted from the
    monotonic `now`. Without a believable reception time, `now` itself.
    """
    now = time.monotonic() if now is None else now
    received = info.get('received_timestamp') if info else None
    if not received:  # 0: the middleware does not fill it in
        return now
    waited = ((time.time_ns() if wall_ns is None else wall_ns) - received) * 1e-9
    return now - waited if 0.0 <= waited <= MAX_QUEUE_DELAY else now


class RosPublisherWatch:
    """The rclpy adapter: poll the graph on wall time, feed sequence numbers, log changes.

    `channels` maps a topic or service name (relative, as the node uses it) to its
    ChannelWatch. A subscription takes its messages through `callback`, which hands the
    wrapped callback `(msg, suspect)`. `on_change` is called when the problems change.
    """

    def __init__(self, node, channels: Iterable[ChannelWatch],
                 on_change: Callable[[], None] | None = None, period: float = GRAPH_PERIOD):
        from rclpy.clock import Clock, ClockType

        self.node = node
        self.watch = PublisherWatch(channels)
        self.on_change = on_change
        self._services: dict[str, tuple] = {}  # service -> (graph key, endpoints)
        if self.watch.enabled:
            self.node.create_timer(period, self.check,
                                   clock=Clock(clock_type=ClockType.STEADY_TIME))

    def problem(self, *channels: str) -> str:
        """Return the problems of `channels` (all when none are given) in one line."""
        return '; '.join(c.problem for name, c in self.watch.channels.items()
                         if c.problem and (not channels or name in channels))

    def callback(self, channel: str, callback: Callable[[object, bool], None]):
        """Return a subscription callback `(msg, info)` that calls `callback(msg, suspect)`."""
        watch = self.watch.channels[channel]

        def on_message(msg, info) -> None:  # two arguments: rclpy then passes the message info
            sequence = info.get('publication_sequence_number') if info else None
            before = watch.problem
            suspect = watch.on_message(sequence, arrival_time(info))
            if suspect:
                self.node.get_logger().error(f'suspect message on {channel} ignored: '
                                             f'{watch.problem}', throttle_duration_sec=2.0)
            if watch.problem != before:  # cheap per message: a flood must not starve the node
                self._report_change()
            callback(msg, suspect)
        return on_message

    def check(self) -> None:
        """Check the graph of every watched channel now."""
        now = time.monotonic()
        for name, watch in self.watch.channels.items():
            if not watch.enabled:
                continue
            try:
                if watch.kind == PUBLISHER:
                    watch.on_graph([Endpoint(i.node_name, i.node_namespace,
                                             tuple(i.endpoint_gid))
                                    for i in self.node.get_publishers_info_by_topic(name)], now)
                else:
                    count, servers = self._servers(name)
                    watch.on_graph(servers, now, count)
            except RuntimeError as e:  # the graph cannot be read (shutting down)
                self.node.get_logger().warning(f'cannot read the graph of {name}: {e}',
                                               throttle_duration_sec=5.0)
        self._report_change()

    def _servers(self, service: str) -> tuple[int, list[Endpoint]]:
        from rclpy.node import NodeNameNonExistentError

        resolved = self.node.resolve_service_name(service)
        count = self.node.count_services(service)
        nodes = tuple(self.node.get_node_names_and_namespaces())
        key = (count, nodes)
        cached = self._services.get(service)
        if cached is not None and cached[0] == key:
            return count, cached[1]
        servers = []
        if count:
            for name, namespace in dict.fromkeys(nodes):
                try:
                    names = self.node.get_service_names_and_types_by_node(name, namespace)
                except NodeNameNonExistentError:
                    continue
                if any(n == resolved for n, _ in names):
                    servers.append(Endpoint(name, namespace))
        self._services[service] = (key, servers)
        return count, servers

    def _report_change(self) -> None:
        if not self.watch.changed():
            return
        text = self.watch.text()
        if text:
            self.node.get_logger().error(f'impostor: {text}')
        else:
            self.node.get_logger().warning('publisher watch: every watched channel is clean '
                                           'again')
        if self.on_change is not None:
            self.on_change()
