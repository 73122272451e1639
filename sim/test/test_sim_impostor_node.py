"""The sim node refuses joint commands while an impostor publishes joint_command."""
import pytest


def test_joint_commands_are_refused_while_an_unexpected_node_publishes_them():
    pytest.importorskip("rclpy")
    pytest.importorskip("safety_interfaces.msg")
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.parameter import Parameter
    from sensor_msgs.msg import JointState

    from safety_common import qos
    from safety_common.testing import RosHarness
    from safety_sim.sim_node import SimNode

    with RosHarness() as harness:
        harness.add(SimNode(context=harness.context, parameter_overrides=[
            Parameter("joint_command_publishers", value=["task_executor"])]))
        probe = harness.add(rclpy.create_node("probe", context=harness.context))
        joints, diagnostics = [], []
        probe.create_subscription(JointState, "joint_states", joints.append, qos.EVENT_STREAM)
        probe.create_subscription(DiagnosticArray, "/diagnostics",
                                  lambda m: diagnostics.extend(m.status), qos.EVENT_STREAM)
        target = {"task_executor": 0.3, "rogue_commander": 1.5}

        def commander(name):
            node = harness.add(rclpy.create_node(name, context=harness.context))
            pub = node.create_publisher(JointState, "joint_command", qos.COMMAND)
            node.create_timer(0.02, lambda: pub.publish(
                JointState(name=["rail_joint"], position=[target[name]])))
            return node

        def rail():
            state = joints[-1]
            return state.position[list(state.name).index("rail_joint")]

        commander("task_executor")
        assert harness.spin_until(lambda: joints and abs(rail() - 0.3) < 0.02, timeout=20.0)
        rogue = commander("rogue_commander")
        mark = len(joints)
        assert harness.spin_until(lambda: any(
            s.name == "sim_node: joint_command publishers" and s.level == b"\x02"
            and "/rogue_commander" in s.message for s in diagnostics), timeout=10.0)
        harness.spin_until(lambda: False, timeout=1.0)
        during = [s.position[list(s.name).index("rail_joint")] for s in joints[mark:]]
        assert during and max(during) < 0.35, "the rail followed the impostor's commands"

        harness.nodes.remove(rogue)
        harness.executor.remove_node(rogue)
        rogue.destroy_node()
        target["task_executor"] = 0.6
        assert harness.spin_until(lambda: abs(rail() - 0.6) < 0.05, timeout=20.0), \
            "the commands of the allowed node were not taken again"
        assert diagnostics[-1].level == b"\x00"
