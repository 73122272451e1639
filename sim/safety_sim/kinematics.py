"""Damped-least-squares inverse kinematics for the iMETRO arm (rail + lift + UR10e), ROS-free.

The solver works on a private ``mujoco.MjData`` so it never disturbs a running simulation. It
uses MuJoCo's site Jacobians (``mj_jacSite``) for the tool centre point ``ee_site`` and solves for
the position and, optionally, the orientation of the gripper:

* ``target_down=True`` makes the gripper point straight down (the site's z axis along world -z),
  leaving the rotation about the vertical free unless ``target_yaw`` is given;
* ``target_yaw`` (radians) additionally fixes the heading of the site's x axis in the world xy
  plane (the fingers close along the site's y axis, i.e. along heading ``target_yaw + pi/2``);
* ``target_tilt`` (radians, with ``target_yaw``) tilts the gripper's approach axis from straight
  down towards that heading (a rotation about the site's y axis): a humanoid reaching down to a
  table in front of it grasps from above at a slant.

The arm is redundant (8 joints for a 5 or 6 dimensional task), so a null-space term pulls the
joints towards a rest posture (``q_rest``, default ``q_init``). Joint ranges are respected by
clamping after every iteration.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Sequence

import mujoco
import numpy as np

#: Joints the IK moves by default: the rail, the lift and the six UR10e joints.
IK_JOINT_NAMES: tuple[str, ...] = (
    "rail_joint",
    "lift_joint",
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
)

EE_SITE = "ee_site"


@dataclass
class IKResult:
    """Outcome of :func:`solve_ik_result`."""

    positions: dict[str, float]
    position_error: float  # metres, |target - achieved|
    orientation_error: float  # radians (0 when no orientation was asked for)
    converged: bool
    iterations: int
    achieved_pos: np.ndarray = field(default_factory=lambda: np.zeros(3))
    achieved_quat: np.ndarray = field(default_factory=lambda: np.array([1.0, 0.0, 0.0, 0.0]))


def _joint_ids(model: mujoco.MjModel, joint_names: Sequence[str]) -> list[int]:
    ids = []
    for name in joint_names:
        jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if jid < 0:
            raise KeyError(f"unknown joint {name!r}")
        if int(model.jnt_type[jid]) not in (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE)):
            raise ValueError(f"joint {name!r} is not a hinge or slide joint")
        ids.append(jid)
    return ids


def target_rotation(
    target_down: bool = True, target_yaw: float | None = None, target_tilt: float = 0.0
) -> np.ndarray | None:
    """Rotation matrix of the site for a downward-pointing gripper with heading ``target_yaw``.

    ``target_tilt`` rotates the site about its own y axis: the approach axis (site z) then points
    ``target_tilt`` radians from straight down towards the heading.
    """
    if target_yaw is None:
        return None
    c, s = np.cos(target_yaw), np.sin(target_yaw)
    rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    r = rz @ np.diag([1.0, -1.0, -1.0]) if target_down else rz
    if target_tilt:
        ct, st = np.cos(target_tilt), np.sin(target_tilt)
        r = r @ np.array([[ct, 0.0, st], [0.0, 1.0, 0.0], [-st, 0.0, ct]])
    return r


def site_pose(
    model: mujoco.MjModel,
    positions: Mapping[str, float],
    site: str = EE_SITE,
    data: mujoco.MjData | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Forward kinematics: world position and quaternion (w, x, y, z) of ``site`` for ``positions``.

    Joints not named keep the values in ``data`` (or the model's ``qpos0`` if no data is given).
    """
    work = mujoco.MjData(model)
    work.qpos[:] = data.qpos if data is not None else model.qpos0
    for name, value in positions.items():
        jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if jid < 0:
            raise KeyError(f"unknown joint {name!r}")
        work.qpos[model.jnt_qposadr[jid]] = value
    mujoco.mj_kinematics(model, work)
    sid = model.site(site).id
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, work.site_xmat[sid])
    return work.site_xpos[sid].copy(), quat


def _dls_step(
    jac: np.ndarray, err: np.ndarray, free: np.ndarray, damping: float, posture: np.ndarray
) -> np.ndarray:
    """Damped least-squares step over the free joints plus a null-space posture term."""
    n = jac.shape[1]
    jf = jac * free  # locked joints get zero columns
    jjt = jf @ jf.T
    jpinv = jf.T @ np.linalg.inv(jjt + damping**2 * np.eye(jjt.shape[0]))
    dq = jpinv @ err
    dq += (np.eye(n) - jpinv @ jf) @ (posture * free)
    return dq * free


def solve_ik_result(
    model: mujoco.MjModel,
    data: mujoco.MjData | None,
    target_pos: Sequence[float],
    target_down: bool = True,
    q_init: Mapping[str, float] | None = None,
    joint_names: Sequence[str] = IK_JOINT_NAMES,
    *,
    target_yaw: float | None = None,
    target_tilt: float = 0.0,
    q_rest: Mapping[str, float] | None = None,
    site: str = EE_SITE,
    max_iterations: int = 500,
    position_tolerance: float = 1e-4,
    orientation_tolerance: float = 1e-3,
    damping: float = 0.02,
    posture_gain: float = 0.1,
    max_step: float = 0.15,
) -> IKResult:
    """Solve the IK and report errors; see :func:`solve_ik` for the arguments."""
    target = np.asarray(target_pos, dtype=float).reshape(3)
    jids = _joint_ids(model, joint_names)
    qadr = np.array([model.jnt_qposadr[j] for j in jids])
    dadr = np.array([model.jnt_dofadr[j] for j in jids])
    lo = np.array([model.jnt_range[j][0] if model.jnt_limited[j] else -np.inf for j in jids])
    hi = np.array([model.jnt_range[j][1] if model.jnt_limited[j] else np.inf for j in jids])
    sid = model.site(site).id

    work = mujoco.MjData(model)
    work.qpos[:] = data.qpos if data is not None else model.qpos0
    if q_init is not None:
        for name, value in q_init.items():
            jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
            if jid < 0:
                raise KeyError(f"unknown joint {name!r}")
            work.qpos[model.jnt_qposadr[jid]] = value
    q = np.clip(work.qpos[qadr].copy(), lo, hi)
    rest = q.copy()
    if q_rest is not None:
        for i, name in enumerate(joint_names):
            if name in q_rest:
                rest[i] = q_rest[name]

    r_target = target_rotation(target_down, target_yaw, target_tilt)
    jacp = np.zeros((3, model.nv))
    jacr = np.zeros((3, model.nv))
    n = len(jids)
    pos_err = np.inf
    rot_err = 0.0
    it = 0
    converged = False
    for it in range(1, max_iterations + 1):
        work.qpos[qadr] = q
        mujoco.mj_kinematics(model, work)
        mujoco.mj_comPos(model, work)
        x = work.site_xpos[sid]
        rmat = work.site_xmat[sid].reshape(3, 3)
        e_pos = target - x
        pos_err = float(np.linalg.norm(e_pos))
        mujoco.mj_jacSite(model, work, jacp, jacr, sid)
        jp = jacp[:, dadr]
        jr = jacr[:, dadr]
        if r_target is not None:
            # full orientation: axis-angle of R_target * R^T (world frame)
            r_err = r_target @ rmat.T
            quat = np.zeros(4)
            mujoco.mju_mat2Quat(quat, r_err.flatten())
            e_rot = np.zeros(3)
            mujoco.mju_quat2Vel(e_rot, quat, 1.0)
            rot_err = float(np.linalg.norm(e_rot))
            jac = np.vstack([jp, jr])
            err = np.concatenate([e_pos, e_rot])
        elif target_down:
            z_cur = rmat[:, 2]
            z_tgt = np.array([0.0, 0.0, -1.0])
            e_rot = np.cross(z_cur, z_tgt)
            # angle between the axes (robust also near 180 degrees)
            rot_err = float(np.arccos(np.clip(np.dot(z_cur, z_tgt), -1.0, 1.0)))
            if rot_err > np.pi / 2:
                # far away: push along a horizontal axis so the cross product is not degenerate
                e_rot = e_rot / (np.linalg.norm(e_rot) + 1e-9) * rot_err
            jac = np.vstack([jp, jr[:2]])
            err = np.concatenate([e_pos, e_rot[:2]])
        else:
            rot_err = 0.0
            jac = jp
            err = e_pos
        if pos_err < position_tolerance and rot_err < orientation_tolerance:
            converged = True
            break
        # active set: a joint at a limit that the step would push further out is locked (its
        # Jacobian column removed) and the step recomputed, so the other joints take over.
        free = np.ones(n, dtype=bool)
        for _ in range(n):
            dq = _dls_step(jac, err, free, damping, posture_gain * (rest - q))
            push_out = ((q <= lo + 1e-9) & (dq < 0)) | ((q >= hi - 1e-9) & (dq > 0))
            push_out &= free
            if not push_out.any():
                break
            free &= ~push_out
        step = np.max(np.abs(dq)) if n else 0.0
        if step > max_step:
            dq *= max_step / step
        q = np.clip(q + dq, lo, hi)

    work.qpos[qadr] = q
    mujoco.mj_kinematics(model, work)
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, work.site_xmat[sid])
    return IKResult(
        positions={name: float(v) for name, v in zip(joint_names, q)},
        position_error=float(np.linalg.norm(target - work.site_xpos[sid])),
        orientation_error=rot_err,
        converged=converged,
        iterations=it,
        achieved_pos=work.site_xpos[sid].copy(),
        achieved_quat=quat,
    )


def solve_ik(
    model: mujoco.MjModel,
    data: mujoco.MjData | None,
    target_pos: Sequence[float],
    target_down: bool = True,
    q_init: Mapping[str, float] | None = None,
    joint_names: Sequence[str] = IK_JOINT_NAMES,
    **kwargs,
) -> dict[str, float]:
    """Joint positions (name -> value) that put ``ee_site`` at ``target_pos``.

    Args:
        model: the scene's ``MjModel``.
        data: ``MjData`` whose ``qpos`` seeds joints not in ``q_init`` (and fixes joints not in
            ``joint_names``); ``None`` uses the model's ``qpos0``. It is never modified.
        target_pos: world position (m) of the tool centre point.
        target_down: make the gripper point straight down (site z axis = world -z).
        q_init: initial guess, joint name -> value (also the default null-space rest posture).
        joint_names: joints the solver may move (default rail, lift and the 6 UR10e joints).
        **kwargs: ``target_yaw``, ``target_tilt``, ``q_rest``, ``site``, ``max_iterations``, tolerances,
            ``damping``, ``posture_gain``, ``max_step``; see :func:`solve_ik_result`.

    Returns:
        dict joint name -> position for every joint in ``joint_names`` (clamped to its range).
        Use :func:`solve_ik_result` to also get the residual errors and a convergence flag.
    """
    return solve_ik_result(model, data, target_pos, target_down, q_init, joint_names, **kwargs).positions
