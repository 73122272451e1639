"""The executor's reduced-speed cap holds on the robots' real kinematics.

JointMotion with a TCP limit drives each scene's task joints (kinematics only, qpos set from
the command) between random goals within the joint ranges; the end-effector site's speed, from
finite differences of its world position, must stay under the limit at every tick. Two caps:
the configured lever arms (a bound in every configuration, so the arm runs well under the
limit), and the MuJoCo Jacobian of `kinematics_model` (exact, so the arm runs at the limit).
"""
import mujoco
import numpy as np
import pytest
import yaml

from safety_sim.household import TASK_JOINT_NAMES, HouseholdSim
from safety_sim.simulation import EE_SITE, JOINT_NAMES, LunarHabitatSim
from task_executor.kinematics import TcpJacobian
from task_executor.motion import JointMotion
from test_parameter_files import ROOT

LIMIT = 0.2  # m/s: the governor's 0.8 x 0.25 m/s


def _config(name):
    path = ROOT / 'src/task_executor/config' / name
    return yaml.safe_load(path.read_text())['task_executor']['ros__parameters']


@pytest.mark.parametrize('cap', ['lever_arms', 'jacobian'])
@pytest.mark.parametrize('scene', ['lunar_habitat', 'household'])
def test_end_effector_speed_stays_under_the_limit(scene, cap):
    base = _config('task_executor.yaml')
    if scene == 'lunar_habitat':
        sim, joints, site, over = LunarHabitatSim(), JOINT_NAMES[:8], EE_SITE, {}
    else:
        sim, joints, site = HouseholdSim(), TASK_JOINT_NAMES, 'ee_site'
        over = _config('task_executor_valkyrie.yaml')
    params = {**base, **over}
    m, d = sim.model, sim.data
    qadr = [m.jnt_qposadr[m.joint(n).id] for n in joints]
    ranges = np.array([m.jnt_range[m.joint(n).id] for n in joints])
    rng = np.random.default_rng(7)
    start = d.qpos[qadr].copy()
    model = sim.model if cap == 'lever_arms' else None
    kinematics = (TcpJacobian(f'package://safety_sim/scenes/{scene}.xml', joints, site)
                  if model is None else None)
    motion = JointMotion(params['max_joint_velocity'], params['max_joint_acceleration'], start,
                         params['tcp_lever_arms'], kinematics.speed if kinematics else None)
    dt, fastest = 0.02, 0.0
    with sim:
        last = d.site_xpos[m.site(site).id].copy()
        for _ in range(6):
            goal = rng.uniform(ranges[:, 0], ranges[:, 1])
            for _ in range(3000):
                q = motion.step(dt, goal, 1.0, LIMIT)
                d.qpos[qadr] = q
                mujoco.mj_kinematics(m, d)
                now = d.site_xpos[m.site(site).id].copy()
                fastest = max(fastest, float(np.linalg.norm(now - last)) / dt)
                last = now
                if motion.distance_to(goal) < 1e-6:
                    break
    if cap == 'lever_arms':  # conservative (summed lever arms), but the arm must really move
        assert 0.25 * LIMIT < fastest <= LIMIT * 1.001, fastest
    else:  # exact at both ends of each tick's step: the arm runs at the limit
        assert 0.95 * LIMIT < fastest <= LIMIT * 1.001, fastest
