"""Print the pinned set of PyPI distributions installed in the venv (for requirements.lock.txt).

Only distributions that pip installed are listed: the ros-* wheels also carry egg-info folders
of their inner packages (rclpy, std_msgs, ...), which are not installable on their own, and the
local ROS tool wheels come from third_party/ros-wheels instead. Training-only distributions
(requirements-train.txt) are left out.
"""
import datetime
import importlib.metadata as md
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
local_list = ROOT / 'third_party/ros-wheels/requirements-local.txt'
local = {line.split('==')[0].lower().replace('_', '-')
         for line in local_list.read_text().splitlines() if '==' in line}
def _names(path: Path) -> set[str]:
    return {line.split('==')[0].strip().lower().replace('_', '-')
            for line in path.read_text().splitlines() if '==' in line and not line.startswith('#')}


# the training closure (requirements-train.txt) is pinned there, not here: leave out what only
# it brings, keep what the run-time lock already had
training_only = _names(ROOT / 'requirements-train.txt') - _names(ROOT / 'requirements.lock.txt')
docs = ROOT / 'requirements-docs.txt'  # the docs tools are pinned there too
training_only |= (_names(docs) - _names(ROOT / 'requirements.lock.txt')) if docs.is_file() else set()


def _runtime_closure() -> set[str]:
    """Return every distribution requirements.txt needs, with its dependencies' own (markers
    evaluated here): these stay in the lock even where the training set needs them too."""
    from packaging.requirements import Requirement

    todo = sorted(_names(ROOT / 'requirements.txt'))
    seen: set[str] = set()
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        try:
            requires = md.requires(name) or []
        except md.PackageNotFoundError:
            continue
        for text in requires:
            req = Requirement(text)
            if req.marker is None or req.marker.evaluate({'extra': ''}):
                todo.append(req.name.lower().replace('_', '-'))
    return seen


training_only -= _runtime_closure()
pins = set()
for dist in md.distributions():
    if dist.read_text('INSTALLER') is None:
        continue
    name = dist.metadata['Name']
    if name.lower().replace('_', '-') in local | training_only | {'pip', 'hrrt'}:
        continue
    pins.add(f'{name}=={dist.version}')
print(f'# Full pinned set from PyPI, frozen on {datetime.date.today()} (Debian 12, CPython 3.11). '
      'Regenerate: make lock')
print('\n'.join(sorted(pins, key=str.lower)))
