"""A robot's joints in a MuJoCo model, set from `sensor_msgs/JointState` names and positions.

The self models of the detector (self occlusion, the depth background) move a copy of the
robot's MJCF to its measured joints. Joint states name hinge and slide joints only, so those are
the joints they can set.
"""
from __future__ import annotations

import math
from typing import Collection, Mapping, Sequence


def robot_joint_addresses(model, robot_bodies: Collection[int]) -> dict[str, int]:
    """qpos address of every hinge and slide joint of `model` on one of `robot_bodies`."""
    import mujoco

    single = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
    return {model.joint(j).name: int(model.jnt_qposadr[j]) for j in range(model.njnt)
            if int(model.jnt_type[j]) in single and int(model.jnt_bodyid[j]) in robot_bodies}


def write_joint_positions(qpos, addresses: Mapping[str, int], names: Sequence[str],
                          positions: Sequence[float]) -> int:
    """Write the finite positions of the named joints `addresses` knows into `qpos`; return how
    many were written (unknown names and NaN positions are skipped)."""
    known = 0
    for name, q in zip(names, positions):
        adr = addresses.get(name)
        if adr is not None and math.isfinite(q):
            qpos[adr] = q
            known += 1
    return known
