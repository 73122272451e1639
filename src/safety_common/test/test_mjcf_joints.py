"""robot_joint_addresses / write_joint_positions on a small MJCF."""
import math

import mujoco
import numpy as np

from safety_common.mjcf_joints import robot_joint_addresses, write_joint_positions

MJCF = """
<mujoco>
  <worldbody>
    <body name="robot">
      <joint name="rail" type="slide"/>
      <geom size="0.1"/>
      <body name="link" pos="0.3 0 0">
        <joint name="elbow" type="hinge" axis="0 1 0"/>
        <geom size="0.05 0.2" type="capsule" pos="0.2 0 0" euler="0 90 0"/>
        <body name="hand" pos="0.4 0 0">
          <joint name="wrist" type="ball"/>
          <geom size="0.05"/>
        </body>
      </body>
    </body>
    <body name="person">
      <freejoint name="person_free"/>
      <geom size="0.1"/>
      <body name="arm">
        <joint name="person_hinge" type="hinge"/>
        <geom size="0.1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
"""


def _robot():
    model = mujoco.MjModel.from_xml_string(MJCF)
    bodies = {model.body(name).id for name in ('robot', 'link', 'hand')}
    return model, bodies


def test_only_the_robots_hinge_and_slide_joints_are_addressed():
    model, bodies = _robot()
    addresses = robot_joint_addresses(model, bodies)
    assert set(addresses) == {'rail', 'elbow'}
    assert addresses['rail'] == int(model.jnt_qposadr[model.joint('rail').id])
    assert addresses['elbow'] == int(model.jnt_qposadr[model.joint('elbow').id])


def test_unknown_names_and_nan_positions_are_skipped():
    model, bodies = _robot()
    addresses = robot_joint_addresses(model, bodies)
    qpos = np.zeros(model.nq)
    written = write_joint_positions(qpos, addresses, ['rail', 'elbow', 'person_hinge', 'nope'],
                                    [0.5, math.nan, 1.0, 2.0])
    assert written == 1
    assert qpos[addresses['rail']] == 0.5
    assert qpos[addresses['elbow']] == 0.0
    assert np.count_nonzero(qpos) == 1
