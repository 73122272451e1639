"""The end effector's speed from the robot's kinematic model (MuJoCo Jacobians).

The summed lever arms of `motion` bound the end effector's speed in every configuration, so in
most configurations they hold the arm well under the limit: the iMETRO retreat to its safe pose
peaked at 0.085 m/s under a 0.2 m/s cap and took 47 s. With the robot's model, the speed of a
joint velocity is exact at the current configuration: v = J_p(q) qdot, the linear part of the
site Jacobian. The executor evaluates it every control tick, where q moves by millimetres.

The model is an MJCF (or URDF) file; only the task joints are set, so a whole scene file with
people and objects in it works as well as the robot alone.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from safety_common.paths import load_mjcf


class TcpJacobian:
    """End-effector speed per joint velocity, from a MuJoCo model of the robot."""

    def __init__(self, model_path: str, joint_names: Sequence[str], site: str):
        import mujoco

        self._mujoco = mujoco
        self.model = load_mjcf(model_path, 'kinematics model')
        self.data = mujoco.MjData(self.model)
        try:
            joints = [self.model.joint(name) for name in joint_names]
            self.site = self.model.site(site).id
        except KeyError as e:
            raise ValueError(f'kinematics model {model_path}: {e.args[0]}') from None
        single = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
        if any(int(self.model.jnt_type[j.id]) not in single for j in joints):
            raise ValueError(f'kinematics model {model_path}: task joints must be hinges or slides')
        self.qpos_index = np.array([self.model.jnt_qposadr[j.id] for j in joints])
        self.dof_index = np.array([self.model.jnt_dofadr[j.id] for j in joints])
        self._jacp = np.zeros((3, self.model.nv))

    def linear_jacobian(self, q: Sequence[float]) -> np.ndarray:
        """Return the 3 x n linear Jacobian of the site over the task joints at `q`."""
        mujoco = self._mujoco
        self.data.qpos[self.qpos_index] = q
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_comPos(self.model, self.data)
        mujoco.mj_jacSite(self.model, self.data, self._jacp, None, self.site)
        return self._jacp[:, self.dof_index].copy()

    def speed(self, q: Sequence[float], qdot: Sequence[float]) -> float:
        """Return the end effector's speed (m/s) for joint velocity `qdot` at `q`."""
        return float(np.linalg.norm(self.linear_jacobian(q) @ np.asarray(qdot, float)))
