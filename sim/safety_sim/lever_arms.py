"""Upper bounds on each task joint's lever arm to the end effector, from the MJCF.

For a revolute joint, the end effector's speed contribution is |qdot| times its distance from
the joint's axis; that distance is at most the length of the kinematic chain from the joint's
anchor to the end-effector site (the sum of the body offsets on the way; triangle
inequality), in any configuration. A prismatic joint contributes |qdot| itself (arm 1).
So ``|v_tcp| <= sum_i arm_i * |qdot_i|`` holds always, which lets the task executor cap the
end effector's speed without a kinematic model (task_executor's ``tcp_lever_arms``).
"""
from __future__ import annotations

import mujoco
import numpy as np


def lever_arm_bounds(model: mujoco.MjModel, joint_names, site: str) -> list[float]:
    """Per joint of ``joint_names``: an upper bound (m) on its axis-to-``site`` distance."""
    site_id = model.site(site).id
    out = []
    for name in joint_names:
        j = model.joint(name)
        if model.jnt_type[j.id] == mujoco.mjtJoint.mjJNT_SLIDE:
            out.append(1.0)
            continue
        joint_body = int(model.jnt_bodyid[j.id])
        # from the site up to the joint's body: site offset, then each body's offset in its parent
        length = float(np.linalg.norm(model.site_pos[site_id]))
        body = int(model.site_bodyid[site_id])
        while body != joint_body:
            if body == 0:
                raise ValueError(f'site {site!r} is not below joint {name!r}')
            length += float(np.linalg.norm(model.body_pos[body]))
            body = int(model.body_parentid[body])
        # the anchor sits at jnt_pos in the joint body's frame
        length += float(np.linalg.norm(model.jnt_pos[j.id]))
        out.append(round(length, 3))
    return out
