"""Helpers shared by the safety_sim tests (a uniquely named module, unlike ``conftest``)."""
from pathlib import Path

import cv2
import numpy as np

from safety_sim.simulation import ASTRONAUT_SUIT_HSV_HIGH, ASTRONAUT_SUIT_HSV_LOW

SIM_DIR = Path(__file__).resolve().parents[1]


def suit_mask(rgb: np.ndarray) -> np.ndarray:
    """Pixels of an RGB image inside the astronaut suit's HSV range."""
    hsv = cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV)
    return cv2.inRange(hsv, ASTRONAUT_SUIT_HSV_LOW, ASTRONAUT_SUIT_HSV_HIGH) > 0
