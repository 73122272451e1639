"""A trial's ground-truth signals as time series: what STL properties are evaluated over.

Both kinds of trial fill the same record: `hrrt trials` (the full graph, from the evaluator's
subscriptions) and the ROS-free fast loop of `hrrt falsify` (sim, detector core, RMAUM and
executor core in one process). Every signal is sampled on the same sim-time axis `t`.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

#: signal name -> (unit, meaning); every TrialSignals holds exactly these columns
COLUMNS = {
    'person_distance': ('m', 'smallest robot-surface to person-surface distance (inf: no person)'),
    'ee_speed': ('m/s', "end effector's speed"),
    'person_in_workspace': ('0/1', 'a person is inside the robot workspace (ground truth)'),
    'moving_on': ('0/1', 'the executor goes on with its task (not paused, holding, mitigating, '
                  'waiting for the operator or aborted)'),
    'person_contact': ('0/1', 'the robot touches a person'),
    'person_detected': ('0/1', "the detector's assessment holds a person"),
}


@dataclass
class TrialSignals:
    """Time series of one trial, on sim time `t` (s, increasing)."""

    t: np.ndarray
    columns: dict[str, np.ndarray] = field(default_factory=dict)

    def __post_init__(self):
        self.t = np.asarray(self.t, dtype=float)
        self.columns = {k: np.asarray(v, dtype=float) for k, v in self.columns.items()}
        missing = sorted(set(COLUMNS) - set(self.columns))
        unknown = sorted(set(self.columns) - set(COLUMNS))
        if missing or unknown:
            raise ValueError(f'trial signals: missing {missing}, unknown {unknown}')
        for name, values in self.columns.items():
            if values.shape != self.t.shape:
                raise ValueError(f'trial signals: {name} has {values.shape[0]} samples, '
                                 f't has {self.t.shape[0]}')
        if self.t.size and np.any(np.diff(self.t) <= 0):
            raise ValueError('trial signals: t must increase strictly')

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    def to_json(self) -> dict:
        # inf (no person) is not JSON: written as null, read back as inf
        def encode(values):
            return [None if not np.isfinite(v) else round(float(v), 4) for v in values]
        return {'t': [round(float(v), 4) for v in self.t],
                **{k: encode(v) for k, v in self.columns.items()}}

    @classmethod
    def from_json(cls, data: dict) -> 'TrialSignals':
        def decode(values):
            return [np.inf if v is None else v for v in values]
        return cls(data['t'], {k: decode(data[k]) for k in COLUMNS})

    def save(self, path: Path) -> None:
        path.write_text(json.dumps(self.to_json()) + '\n')

    @classmethod
    def load(cls, path: Path) -> 'TrialSignals':
        return cls.from_json(json.loads(path.read_text()))
