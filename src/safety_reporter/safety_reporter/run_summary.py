"""Record what happened during a run and summarise it on one screen (ROS-free)."""
from __future__ import annotations

from dataclasses import dataclass, field

TERMINAL_STATES = ('aborted', 'done')


@dataclass(frozen=True)
class Event:
    """Something that changed: a report, a decision or an executor state."""

    time: float
    kind: str  # 'report', 'decision', 'state'
    text: str


@dataclass
class RunRecorder:
    """Collect changes of reports, decisions and executor states, in time order."""

    events: list[Event] = field(default_factory=list)
    first_hazard_time: float | None = None
    hazards_seen: dict[str, str] = field(default_factory=dict)
    last_state: str = ''
    last_action: str = ''
    last_report: str = ''
    at_safe_pose: bool = False
    terminal_since: float | None = None

    def on_report(self, time: float, sequence: int, level: str, summary: str,
                  hazards: dict[str, str]) -> Event | None:
        """Record a report; return an event when it is new."""
        for name, words in hazards.items():
            self.hazards_seen.setdefault(name, words)
            if self.first_hazard_time is None:
                self.first_hazard_time = time
        text = f'{level}: {summary}'
        if text == self.last_report:
            return None  # same words, e.g. only the robot's activity changed
        self.last_report = text
        return self._add(time, 'report', f'#{sequence} {text}')

    def on_decision(self, time: float, action: str, explanation: str,
                    hazard_names: tuple[str, ...] = ()) -> Event | None:
        """Record a decision; return an event when its action changed."""
        if hazard_names and self.first_hazard_time is None:
            self.first_hazard_time = time
        if action == self.last_action:
            return None
        self.last_action = action
        return self._add(time, 'decision', f'{action}: {explanation}')

    def on_state(self, time: float, state: str, reason: str, at_safe_pose: bool) -> Event | None:
        """Record an executor state; return an event when it changed."""
        self.at_safe_pose = at_safe_pose
        if state in TERMINAL_STATES and (state == 'done' or at_safe_pose):
            if self.terminal_since is None:
                self.terminal_since = time
        else:
            self.terminal_since = None
        if state == self.last_state:
            return None
        self.last_state = state
        return self._add(time, 'state', f'{state}: {reason}')

    def finished(self, now: float, linger: float) -> bool:
        """Return whether the task ended at least `linger` seconds ago."""
        return self.terminal_since is not None and now - self.terminal_since >= linger

    def first(self, kind: str, prefix: str, after: float | None = None) -> float | None:
        """Return the time of the first event of `kind` whose text starts with `prefix`."""
        for e in self.events:
            if e.kind == kind and e.text.startswith(prefix) and (after is None or e.time >= after):
                return e.time
        return None

    def summary(self, environment: str, robot: str, width: int = 78) -> str:
        """Return a one-screen summary of the run."""
        bar = '=' * width
        lines = [bar, f' HRRT safety run summary: {environment}, robot {robot}', bar]
        lines.append(f' outcome       : {self.last_state or "unknown"}'
                     + (' (arm at safe pose)' if self.at_safe_pose else ''))
        if self.hazards_seen:
            lines.append(f' first hazard  : t = {self.first_hazard_time:.2f} s (sim), first decision '
                         'or report naming it')
            for name, words in self.hazards_seen.items():
                lines.append(f'   - {name}: {words}')
        else:
            lines.append(' hazards seen  : none')
        lines.append(' decisions     :')
        lines += [f'   t = {e.time:7.2f} s  {_clip(e.text, width - 18)}'
                  for e in self.events if e.kind == 'decision']
        lines.append(' executor      :')
        lines += [f'   t = {e.time:7.2f} s  {_clip(e.text, width - 18)}'
                  for e in self.events if e.kind == 'state']
        if self.first_hazard_time is not None:
            paused = self.first('state', 'paused', self.first_hazard_time)
            safe = self.first('state', 'aborted', self.first_hazard_time)
            if paused is not None:
                lines.append(f' reaction      : hazard -> task paused in '
                             f'{paused - self.first_hazard_time:.2f} s')
            if safe is not None:
                lines.append(f'                 hazard -> arm at safe pose in '
                             f'{safe - self.first_hazard_time:.2f} s')
        lines.append(f' reports       : {sum(e.kind == "report" for e in self.events)} distinct;'
                     f' last {_clip(self.last_report, width - 32)}')
        lines.append(bar)
        return '\n'.join(lines)

    def to_dict(self, environment: str, robot: str) -> dict:
        """Return the run as a JSON-serialisable timeline."""
        return {
            'environment': environment, 'robot': robot,
            'outcome': self.last_state, 'at_safe_pose': self.at_safe_pose,
            'first_hazard_time': self.first_hazard_time,
            'hazards_seen': dict(self.hazards_seen),
            'timeline': [{'time': round(e.time, 3), 'kind': e.kind, 'text': e.text}
                         for e in self.events],
        }

    def markdown(self, environment: str, robot: str) -> str:
        """Return the run as a Markdown report: outcome, hazards, then the timeline."""
        lines = [f'# Safety run report: {environment}, robot {robot}', '',
                 f'- Outcome: **{self.last_state or "unknown"}**'
                 + (' (arm at safe pose)' if self.at_safe_pose else '')]
        if self.hazards_seen:
            lines.append(f'- First hazard at t = {self.first_hazard_time:.2f} s (sim time)')
            lines += [f'  - `{name}`: {words}' for name, words in self.hazards_seen.items()]
        else:
            lines.append('- No hazard seen')
        lines += ['', '## Timeline', '', '| t (s) | what | |', '|---:|---|---|']
        lines += [f'| {e.time:.2f} | {e.kind} | {e.text.replace("|", "/")} |'
                  for e in self.events]
        return '\n'.join(lines) + '\n'

    def _add(self, time: float, kind: str, text: str) -> Event:
        event = Event(time, kind, text)
        self.events.append(event)
        return event


def _clip(text: str, width: int) -> str:
    return text if len(text) <= width else text[:max(width - 3, 0)] + '...'
