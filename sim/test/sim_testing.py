"""Helpers shared by the safety_sim tests (a uniquely named module, unlike ``conftest``)."""
from pathlib import Path

import cv2
import mujoco
import numpy as np

from safety_sim.simulation import ASTRONAUT_SUIT_HSV_HIGH, ASTRONAUT_SUIT_HSV_LOW

SIM_DIR = Path(__file__).resolve().parents[1]


def suit_mask(rgb: np.ndarray) -> np.ndarray:
    """Pixels of an RGB image inside the astronaut suit's HSV range."""
    hsv = cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV)
    return cv2.inRange(hsv, ASTRONAUT_SUIT_HSV_LOW, ASTRONAUT_SUIT_HSV_HIGH) > 0


def hsv_mask(rgb: np.ndarray, low, high) -> np.ndarray:
    """Pixels of an RGB image inside an HSV range (OpenCV scale)."""
    return cv2.inRange(cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV), tuple(low), tuple(high)) > 0


def geom_truth(sim, camera: str, geoms) -> np.ndarray:
    """Pixels where one of ``geoms`` is visible in ``camera`` (segmentation render)."""
    r = sim._get_renderer()
    r.enable_segmentation_rendering()
    try:
        r.update_scene(sim.data, camera=camera)
        seg = r.render()
    finally:
        r.disable_segmentation_rendering()
    return np.isin(seg[..., 0], list(geoms)) & (seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM))


def shirt_geoms(sim, who: str) -> list[int]:
    """Geoms of ``who`` ('person' or 'passerby') that wear the orange shirt material."""
    shirt = sim.model.material("shirt").id
    return [g for g in range(sim.model.ngeom)
            if sim.model.geom_matid[g] == shirt and sim.model.geom(g).name.startswith(who + "_")]


def blob_bottom_centre(mask: np.ndarray) -> tuple[float, float]:
    """Bottom-centre of a mask's bounding box, as the hazard detector's region rules test it."""
    ys, xs = np.nonzero(mask)
    return (xs.min() + xs.max() + 1) / 2.0, float(min(ys.max() + 1, mask.shape[0] - 1))


def inside(polygon_px: np.ndarray, point) -> bool:
    return cv2.pointPolygonTest(np.asarray(polygon_px, np.float32), (float(point[0]), float(point[1])), False) >= 0
