"""The on-robot package imports neither the simulator nor the offline tooling.

hazard_detector is what the robot runs; rendering, detect-eval and training live in
hazard_detector_tools, which depends on safety_sim. Every import statement of every module is
read from the source (the ones inside functions too, which a plain import would not run), and
each module is then imported in a fresh interpreter where both packages cannot be found.
"""
import ast
import os
import subprocess
import sys
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / 'hazard_detector'
OFF_ROBOT = ('safety_sim', 'hazard_detector_tools')
MODULES = sorted(p.stem for p in PACKAGE.glob('*.py') if p.stem != '__init__')


def imported_modules(source: str) -> list[tuple[int, str]]:
    """Return (line, module) for every absolute import in `source`, wherever it stands.

    A call of ``importlib.import_module`` or ``__import__`` with a literal name counts as well.
    """
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found.append((node.lineno, node.module))
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant) \
                and isinstance(node.args[0].value, str):
            name = ast.unparse(node.func)
            if name in ('importlib.import_module', 'import_module', '__import__'):
                found.append((node.lineno, node.args[0].value))
    return found


def off_robot_imports(source: str) -> list[tuple[int, str]]:
    """Return the imports in `source` of a package the robot does not run."""
    return [(line, name) for line, name in imported_modules(source)
            if name.split('.')[0] in OFF_ROBOT]


@pytest.mark.parametrize('source, expected', [
    ('import safety_sim.simulation\n', [(1, 'safety_sim.simulation')]),
    ('def f():\n    from hazard_detector_tools.dataset import make_scene\n',
     [(2, 'hazard_detector_tools.dataset')]),
    ('import importlib\nimportlib.import_module("safety_sim")\n', [(2, 'safety_sim')]),
    ('from hazard_detector.detector import HazardDetector\nfrom . import yolo\n', []),
    ('# from safety_sim import gl\nDOC = "safety_sim.gl chooses the back-end"\n', []),
])
def test_the_reader_finds_an_off_robot_import_wherever_it_stands(source, expected):
    assert off_robot_imports(source) == expected


def test_the_package_has_the_modules_the_node_runs():
    assert {'hazard_detector_node', 'detector', 'depth_worker'} <= set(MODULES)


@pytest.mark.parametrize('module', MODULES)
def test_no_on_robot_module_imports_the_simulator_or_the_tools(module):
    path = PACKAGE / f'{module}.py'
    found = off_robot_imports(path.read_text(encoding='utf-8'))
    assert not found, [f'{path.name}:{line}: imports {name}' for line, name in found]


BLOCKED_IMPORT = r"""
import importlib, importlib.abc, json, sys
BLOCKED = %r


class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split('.')[0] in BLOCKED:
            raise ModuleNotFoundError(f'{name} is not on the robot', name=name)


sys.meta_path.insert(0, Block())
for module in sys.argv[1:]:
    importlib.import_module(f'hazard_detector.{module}')
print(json.dumps(sorted(m for m in sys.modules if m.split('.')[0] in BLOCKED)))
""" % (OFF_ROBOT,)


def test_every_module_imports_where_neither_package_can_be_found():
    run = subprocess.run([sys.executable, '-c', BLOCKED_IMPORT, *MODULES],
                         capture_output=True, text=True, timeout=120,
                         env=dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p)))
    assert run.returncode == 0, run.stderr[-2000:]
    assert run.stdout.strip().splitlines()[-1] == '[]'
