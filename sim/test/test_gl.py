"""MuJoCo's back-end is chosen for a headless machine, and a machine that cannot render says so."""
import os
import subprocess
import sys
from pathlib import Path

from safety_sim.gl import choose_backend

ROOT = Path(__file__).resolve().parents[2]


def test_egl_is_chosen_only_when_unset_and_headless():
    headless = {}
    assert choose_backend(headless) == 'egl' and headless['MUJOCO_GL'] == 'egl'
    empty = {'MUJOCO_GL': ''}
    assert choose_backend(empty) == 'egl'
    with_display = {'DISPLAY': ':0'}
    assert choose_backend(with_display) == 'glfw' and 'MUJOCO_GL' not in with_display
    assert choose_backend({'WAYLAND_DISPLAY': 'wayland-0'}) == 'glfw'
    explicit = {'MUJOCO_GL': 'osmesa'}
    assert choose_backend(explicit) == 'osmesa' and explicit['MUJOCO_GL'] == 'osmesa'


def _without_gl_settings() -> dict:
    env = {k: v for k, v in os.environ.items() if k not in ('MUJOCO_GL', 'DISPLAY',
                                                           'WAYLAND_DISPLAY')}
    env['PYTHONPATH'] = os.pathsep.join([str(ROOT / 'sim'), env.get('PYTHONPATH', '')])
    return env


def test_a_headless_process_renders_without_mujoco_gl_set():
    code = ('import os, safety_sim; from safety_sim.gl import check_rendering; '
            'check_rendering(); print(os.environ["MUJOCO_GL"])')
    run = subprocess.run([sys.executable, '-c', code], env=_without_gl_settings(),
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr[-2000:]
    assert run.stdout.strip() == 'egl'


def test_hrrt_detect_eval_fails_at_once_naming_the_fix_where_mujoco_cannot_render(tmp_path):
    env = dict(_without_gl_settings(), MUJOCO_GL='glfw')  # GLFW with no display cannot render
    env['PYTHONPATH'] = os.pathsep.join([str(ROOT / 'src' / 'hrrt'), str(ROOT / 'src' /
                                         'hazard_detector'), str(ROOT / 'src' /
                                         'hazard_detector_tools'), env['PYTHONPATH']])
    run = subprocess.run([sys.executable, '-W', 'ignore', '-m', 'hrrt.cli', 'detect-eval',
                          '--env', 'lunar_habitat', '--n', '4', '--out', str(tmp_path / 'ev')],
                         env=env, capture_output=True, text=True, timeout=120)
    assert run.returncode == 2, (run.stdout[-1000:], run.stderr[-2000:])
    lines = [line for line in run.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and 'Traceback' not in run.stderr, run.stderr
    assert lines[0].startswith('hrrt detect-eval: error: this verb needs MuJoCo rendering')
    assert 'MUJOCO_GL=egl' in lines[0]
    assert not (tmp_path / 'ev').exists()
