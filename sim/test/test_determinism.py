"""Same seed, same commands -> the same simulation, bit for bit; another seed differs."""
import numpy as np

from safety_sim.waypoints import WORK_POSTURE, move_linear


def _run(make_sim, seed):
    sim = make_sim(seed=seed, astronaut_entry_time=1.0)
    target = dict(WORK_POSTURE, rail_joint=0.8, gripper_joint=0.01)
    move_linear(sim, target, max_speed=1.0)
    sim.step_for(max(0.0, sim.astronaut_entry_time + 1.0 - sim.time))
    _, q = sim.joint_positions()
    _, v = sim.joint_velocities()
    return (sim.astronaut_entry_time, q, v, sim.astronaut_position(), sim.sample_position(),
            sim.render_camera(), sim.ground_truth_hazards())


def test_same_seed_same_run(make_sim):
    a = _run(make_sim, 5)
    b = _run(make_sim, 5)
    assert a[0] == b[0]
    for x, y in zip(a[1:6], b[1:6]):
        assert np.array_equal(x, y)
    assert a[6] == b[6]


def test_other_seed_other_astronaut(make_sim):
    a = make_sim(seed=1)
    b = make_sim(seed=2)
    assert a.astronaut_entry_time != b.astronaut_entry_time
    a.step_for(a.astronaut_entry_time + 3.0)
    b.step_for(a.astronaut_entry_time + 3.0)
    assert not np.allclose(a.astronaut_position(), b.astronaut_position())


def test_household_same_seed_same_run(make_household):
    from safety_sim.household_waypoints import WORK_POSTURE

    def run(seed):
        sim = make_household(seed=seed, scenario="slow_down_passerby", person_entry_time=0.5,
                             randomize_lighting=True, randomize_objects=True)
        move_linear(sim, dict(WORK_POSTURE, gripper_joint=0.01), max_speed=1.0)
        sim.step_for(1.0)
        return (sim.joint_positions()[1], sim.joint_velocities()[1], sim.passerby_position(),
                sim.person_position(), sim.tool_position(), sim.render_camera(), sim.ground_truth_hazards())

    a, b = run(4), run(4)
    for x, y in zip(a[:6], b[:6]):
        assert np.array_equal(x, y)
    assert a[6] == b[6]
    c = run(5)
    assert not np.allclose(a[2], c[2])
