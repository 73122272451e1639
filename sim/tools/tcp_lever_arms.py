"""Print the task executor's ``tcp_lever_arms`` for both robots, computed from the MJCF scenes.

    python sim/tools/tcp_lever_arms.py

Copy the lines into src/task_executor/config/task_executor.yaml (iMETRO) and
task_executor_valkyrie.yaml; test/test_parameter_files.py checks they still bound the scenes.
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from safety_sim.household import TASK_JOINT_NAMES, HouseholdSim  # noqa: E402
from safety_sim.lever_arms import lever_arm_bounds  # noqa: E402
from safety_sim.simulation import EE_SITE, JOINT_NAMES, LunarHabitatSim  # noqa: E402

if __name__ == "__main__":
    with LunarHabitatSim() as lunar:
        print("imetro:   tcp_lever_arms:", lever_arm_bounds(lunar.model, JOINT_NAMES[:8], EE_SITE))
    with HouseholdSim() as house:
        print("valkyrie: tcp_lever_arms:", lever_arm_bounds(house.model, TASK_JOINT_NAMES, "ee_site"))
