#!/usr/bin/env python3
"""Compose the README's picture of the demo: the scene and camera beside the console's report.

    python docs/tools/demo_figure.py CONSOLE_LOG [OUT_PNG]

CONSOLE_LOG is the output of one run of `make demo` (or of `ros2 launch safety_bringup
lunar_habitat_demo.launch.py`); the report console's lines are taken from it as they are
(only the `[report_console-N] ` prefix is cut). The pictures are sim/docs/lunar_habitat_scene.png
and lunar_habitat_camera.png, rendered by sim/tools/render_docs.py.
"""
from __future__ import annotations

import re
import textwrap
import sys
from pathlib import Path

from PIL import Image, ImageDraw, ImageFont

ROOT = Path(__file__).resolve().parents[2]
FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf"
WIDTH = 80  # characters of console text per line
PREFIX = re.compile(r"^\[report_console-\d+\] ?")


def console_lines(log: Path) -> list[str]:
    """Return the report console's lines of a demo log, wrapped to WIDTH characters."""
    lines = [PREFIX.sub("", line.rstrip("\n")) for line in log.read_text().splitlines()
             if PREFIX.match(line) and "process has finished" not in line]
    wrapped = []
    for line in lines:  # long reports wrap under their text, as a narrow terminal shows them
        wrapped += textwrap.wrap(line, WIDTH, subsequent_indent=" " * 13) or [""]
    return wrapped


def compose(log: Path, out: Path) -> None:
    scene = Image.open(ROOT / "sim/docs/lunar_habitat_scene.png").convert("RGB")
    camera = Image.open(ROOT / "sim/docs/lunar_habitat_camera.png").convert("RGB")
    lines = console_lines(log)
    font = ImageFont.truetype(FONT, 13)
    line_h = 17
    text_w = max(int(font.getlength(line)) for line in lines) + 24
    height = max(scene.height, line_h * len(lines) + 24)
    canvas = Image.new("RGB", (scene.width + text_w, height), (24, 26, 30))
    canvas.paste(scene, (0, 0))
    canvas.paste(camera, (scene.width - camera.width - 8, scene.height - camera.height - 8))
    draw = ImageDraw.Draw(canvas)
    draw.rectangle([scene.width - camera.width - 9, scene.height - camera.height - 9,
                    scene.width - 8, scene.height - 8], outline=(230, 230, 230))
    draw.text((scene.width - camera.width - 4, scene.height - camera.height - 6),
              "workspace camera", fill=(255, 255, 255), font=font)
    for i, line in enumerate(lines):
        colour = (255, 196, 92) if " WARN " in line else (214, 222, 230)
        draw.text((scene.width + 12, 12 + i * line_h), line, fill=colour, font=font)
    canvas.save(out, optimize=True)
    print(f"{out}: {canvas.width}x{canvas.height}, {len(lines)} console lines")


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    compose(Path(sys.argv[1]), Path(sys.argv[2]) if len(sys.argv) == 3 else
            ROOT / "docs/assets/img/demo.png")
