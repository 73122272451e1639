"""Join a second camera's assessments to the main camera's: one hazard array for both views.

Each view has its own detector (colours, rules, k-of-n filter). The main camera paces the
output: each of its assessments is joined with the second view's latest one, when that is
recent. A hazard confirmed in either view is present (a person one camera cannot see, the other
may); the status is the main view's, DEGRADED at least when the second view is unusable or
silent, since what only it could see may then be missed.

A joined hazard remembers what each view saw of it (`JoinedHazard.views`: source, confidence
and image region per camera), so that depth can confirm each view's evidence in that view's own
image (`depth_worker.join_depth`).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

from hazard_detector.detector import (STATUS_DEGRADED, STATUS_ERROR, STATUS_OK, Assessment,
                                      DetectedHazard)

#: the name `ViewEvidence.view` gives the main camera
MAIN_VIEW = ''


@dataclass(frozen=True)
class ViewEvidence:
    """What one camera's colour detector saw of a hazard."""

    view: str  # the camera's view name; MAIN_VIEW for the main camera
    source: str
    confidence: float
    region: tuple[int, int, int, int]  # x, y, width, height in that camera's image (pixels)


@dataclass(frozen=True)
class JoinedHazard(DetectedHazard):
    """A hazard of the joined views, with every view's own evidence of it."""

    views: tuple[ViewEvidence, ...] = ()


def view_evidence(hazard: DetectedHazard) -> tuple[ViewEvidence, ...]:
    """Return what each view saw of `hazard` (a hazard of one view: the main camera's)."""
    views = getattr(hazard, 'views', ())
    if views:
        return tuple(views)
    return (ViewEvidence(MAIN_VIEW, hazard.source, hazard.confidence, hazard.region),)


def with_views(hazard: DetectedHazard, views: tuple[ViewEvidence, ...]) -> JoinedHazard:
    """Return `hazard` as a JoinedHazard carrying `views`."""
    fields = {f: getattr(hazard, f) for f in DetectedHazard.__dataclass_fields__}
    return JoinedHazard(**fields, views=tuple(views))


class SecondView:
    """The latest assessment of a second camera, and how it joins the main camera's."""

    def __init__(self, name: str, max_age: float):
        if not max_age > 0.0:
            raise ValueError(f'second view {name!r}: max_age must be > 0 s, got {max_age}')
        self.name = name
        self.max_age = float(max_age)
        self._latest: Assessment | None = None
        self._stamp: float | None = None

    def update(self, stamp: float, assessment: Assessment) -> None:
        """Keep `assessment`, of the second camera's frame stamped `stamp` (s)."""
        self._latest, self._stamp = assessment, float(stamp)

    def reset(self) -> None:
        self._latest, self._stamp = None, None

    def join(self, stamp: float, main: Assessment) -> Assessment:
        """Return `main` (of the main camera's frame at `stamp`) with this view's hazards added.

        A hazard both views confirm keeps the main view's entry, with the higher confidence.
        Each joined hazard is a `JoinedHazard` that lists both views' evidence of it.
        """
        problem = self._problem(stamp)
        if problem:
            if main.status == STATUS_ERROR:
                return main
            message = '; '.join(m for m in (main.message, problem) if m)
            return replace(main, status=max(main.status, STATUS_DEGRADED), message=message)
        second = self._latest
        hazards = {h.name: h for h in main.hazards}
        for h in second.hazards:
            mine = hazards.get(h.name)
            theirs = tuple(replace(e, view=self.name) for e in view_evidence(h))
            if mine is None:
                hazards[h.name] = with_views(replace(h, source=f'{h.source}@{self.name}'), theirs)
            else:
                joined = replace(mine, confidence=max(mine.confidence, h.confidence))
                hazards[h.name] = with_views(joined, view_evidence(mine) + theirs)
        status, messages = main.status, [main.message] if main.message else []
        if second.status != STATUS_OK:
            status = max(status, STATUS_DEGRADED)
            messages.append(f'{self.name}: {second.message}')
        return replace(main, status=status, message='; '.join(messages),
                       hazards=[hazards[n] for n in sorted(hazards)])

    def _problem(self, stamp: float) -> str:
        """Why the second view cannot join the frame at `stamp`; '' when it can."""
        if self._latest is None:
            return f'{self.name}: no frame yet; what only it can see may be missed'
        if self._latest.status == STATUS_ERROR:
            return (f'{self.name} unusable ({self._latest.message}); what only it can see may '
                    'be missed')
        age = stamp - self._stamp
        if age > self.max_age:
            return (f'{self.name}: latest frame {age:.3f} s older than this one (at most '
                    f'{self.max_age:g} s); what only it can see may be missed')
        if age < -self.max_age:
            return (f'{self.name}: latest frame {-age:.3f} s newer than this one (the clock '
                    'went back)')
        return ''
