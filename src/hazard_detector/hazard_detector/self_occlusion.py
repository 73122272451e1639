"""How much of an image region the robot's own body hides from the camera.

A camera on the robot (Valkyrie's head) or beside it (iMETRO's workspace camera) sees the
workspace past the robot's arms, and an arm can hide a person standing there: the detector then
misses them, and says nothing, unless it knows where its own body is. This module knows: it
casts rays from the camera, through a grid of points over the region, into the robot's MuJoCo
model at its current joint positions (`sensor_msgs/JointState`), and counts the rays whose first
hit is the robot (the bodies named, with their subtrees). Real robots filter themselves out of
their sensors the same way, from the URDF (`robot_self_filter`).

The model may be a whole scene file: only the named joints move, and the objects and people of
the scene stay at the poses the file gives them, out of the workspace, where they hide nothing.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Sequence

import cv2
import numpy as np

from safety_common.mjcf_joints import robot_joint_addresses, write_joint_positions
from safety_common.paths import load_mjcf

#: rays per image side, before the region's polygon keeps those inside it
GRID_COLUMNS, GRID_ROWS = 32, 24


class SelfOcclusion:
    """The share of an image region whose view the robot's own body blocks."""

    def __init__(self, model_path: str | Path, camera: str, robot_bodies: Sequence[str],
                 polygon: Sequence[Sequence[float]]):
        import mujoco

        self._mujoco = mujoco
        self.model = load_mjcf(model_path, 'self model')
        self.data = mujoco.MjData(self.model)
        try:
            self.camera = self.model.camera(camera).id
            roots = [self.model.body(name).id for name in robot_bodies]
        except KeyError as e:
            raise ValueError(f'self model {model_path}: {e.args[0]}') from None
        if not roots:
            raise ValueError(f'self model {model_path}: no robot bodies named')
        robot = self._subtrees(roots)
        self.robot_geom = np.isin(self.model.geom_bodyid, sorted(robot))
        self._camera_body = int(self.model.cam_bodyid[self.camera])
        self._qpos_of = robot_joint_addresses(self.model, robot)
        if len(polygon) < 3:
            raise ValueError('self occlusion region needs at least 3 points')
        self.points = _grid_inside(np.asarray(polygon, float))
        if len(self.points) == 0:
            raise ValueError('self occlusion region contains no grid point')
        self._directions: dict[float, np.ndarray] = {}
        self.joints_set = False
        mujoco.mj_kinematics(self.model, self.data)

    @property
    def joint_names(self) -> tuple[str, ...]:
        """The robot's hinge and slide joints that joint states can set."""
        return tuple(self._qpos_of)

    def set_joints(self, names: Sequence[str], positions: Sequence[float]) -> int:
        """Move the model's joints to a joint state's positions; return how many were known."""
        known = write_joint_positions(self.data.qpos, self._qpos_of, names, positions)
        if known:
            self._mujoco.mj_kinematics(self.model, self.data)
            self.joints_set = True
        return known

    def forget_joints(self) -> None:
        """Say the joint positions are no longer known (the joint states stopped)."""
        self.joints_set = False

    def fraction(self, aspect: float) -> float:
        """Return the share of the region's rays that hit the robot first, for an image of
        width / height `aspect`."""
        mujoco = self._mujoco
        mujoco.mj_camlight(self.model, self.data)
        rotation = self.data.cam_xmat[self.camera].reshape(3, 3)
        vec = (self._camera_directions(aspect) @ rotation.T).ravel()
        n = len(self.points)
        geom = np.full(n, -1, np.int32)
        dist = np.zeros(n)
        mujoco.mj_multiRay(self.model, self.data, self.data.cam_xpos[self.camera].copy(), vec,
                           None, True, self._camera_body, geom, dist, None, n, 1e3)
        hit = geom >= 0
        return float(np.count_nonzero(self.robot_geom[geom[hit]])) / n

    def _camera_directions(self, aspect: float) -> np.ndarray:
        key = round(aspect, 4)
        if key not in self._directions:
            # MuJoCo's camera looks along -z with y up; fovy is the full vertical angle
            tan_half = math.tan(math.radians(float(self.model.cam_fovy[self.camera])) / 2)
            u, v = self.points[:, 0], self.points[:, 1]
            d = np.stack([(2 * u - 1) * tan_half * aspect, (1 - 2 * v) * tan_half,
                          -np.ones_like(u)], axis=1)
            self._directions[key] = d / np.linalg.norm(d, axis=1, keepdims=True)
        return self._directions[key]

    def _subtrees(self, roots: Sequence[int]) -> set[int]:
        parent = self.model.body_parentid
        inside = set()
        for body in range(self.model.nbody):
            b = body
            while b > 0 and b not in roots:
                b = int(parent[b])
            if b in roots:
                inside.add(body)
        return inside


def _grid_inside(polygon: np.ndarray) -> np.ndarray:
    """Return the grid's points (normalised image coordinates) inside `polygon`."""
    us = (np.arange(GRID_COLUMNS) + 0.5) / GRID_COLUMNS
    vs = (np.arange(GRID_ROWS) + 0.5) / GRID_ROWS
    contour = polygon.astype(np.float32).reshape(-1, 1, 2)
    return np.array([(u, v) for v in vs for u in us
                     if cv2.pointPolygonTest(contour, (float(u), float(v)), False) >= 0])
