"""MuJoCo's OpenGL back-end: EGL by default on a headless machine, and a check that it renders.

MuJoCo picks its back-end from MUJOCO_GL when `mujoco` is first imported. Unset on a machine
with no display, it falls back to GLFW, which has no window system to open, and every render
fails with "an OpenGL platform library has not been loaded into this process". The package's
`__init__` calls `choose_backend` before any of its modules imports mujoco, so the simulator and
every `hrrt` verb that renders work without `source scripts/env.sh`; children (the simulator
node of `hrrt trials`) inherit the choice through the environment.
"""
from __future__ import annotations

import os
from typing import MutableMapping

FIX = ('use MUJOCO_GL=egl (the default when MUJOCO_GL is unset and no display is present) with '
       'EGL and Mesa installed (Debian: libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1; `make setup` '
       'installs them), or MUJOCO_GL=osmesa with libosmesa6')


class RenderingUnavailable(OSError):
    """MuJoCo cannot render here: the message names the back-end and the fix."""


def choose_backend(environ: MutableMapping[str, str] = os.environ) -> str:
    """Set MUJOCO_GL to 'egl' when it is unset and no display is present; return the choice.

    A display (DISPLAY or WAYLAND_DISPLAY) keeps MuJoCo's own default (GLFW), and an explicit
    MUJOCO_GL is never overridden.
    """
    if not environ.get('MUJOCO_GL'):
        if environ.get('DISPLAY') or environ.get('WAYLAND_DISPLAY'):
            return 'glfw'
        environ['MUJOCO_GL'] = 'egl'
    return environ['MUJOCO_GL']


def check_rendering(what: str = 'rendering') -> None:
    """Render one small frame of an empty model; raise RenderingUnavailable if that fails.

    A GL context alone proves nothing: GLFW without a display only warns when it is created.
    """
    backend = os.environ.get('MUJOCO_GL', 'glfw (MuJoCo\'s default)')
    try:
        import mujoco

        renderer = mujoco.Renderer(mujoco.MjModel.from_xml_string('<mujoco/>'), 8, 8)
        try:
            renderer.render()
        finally:
            renderer.close()
    except Exception as e:  # mujoco raises plain RuntimeError/ImportError/FatalError kinds
        detail = ' '.join(str(e).split()) or type(e).__name__
        raise RenderingUnavailable(
            f'{what} needs MuJoCo rendering, which fails with MUJOCO_GL={backend} ({detail}): '
            f'{FIX}') from None
