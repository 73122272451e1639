"""Load an RMAUM for a node, and refuse one that does not fit the environment it is used in."""
from __future__ import annotations

from pathlib import Path

from hrrt.knowledge import load_environment
from hrrt.rmaum import RmaumModel


def load_checked_model(path: str | Path, environment: str) -> RmaumModel:
    """Return the RMAUM at `path`, checked against `environment`'s hazard vocabulary.

    Raises ValueError (ModelLoadError for the file itself) with a message that names the file
    when it is missing, corrupt, for another environment, or speaks of other hazards than the
    environment's hazard table, which is what the detector reports.
    """
    model = RmaumModel.load(path)
    if model.environment != environment:
        raise ValueError(f'{path}: this is the {model.environment} model, not {environment}')
    expected = set(load_environment(environment).hazard_names)
    known = set(model.knowledge.hazard_names)
    if known != expected:
        missing = ', '.join(sorted(expected - known)) or 'none'
        extra = ', '.join(sorted(known - expected)) or 'none'
        raise ValueError(f'{path}: the model\'s hazards do not match the {environment} hazard '
                         f'table (missing: {missing}; unexpected: {extra})')
    return model
