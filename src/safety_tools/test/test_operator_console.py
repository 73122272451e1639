"""The operator console, as a real process: a person's typed answer reaches the robot."""
import subprocess
import sys
import time

import rclpy

from safety_common.testing import RosHarness
from safety_interfaces.srv import OperatorRequest


def test_typed_answer_is_sent_and_marked_as_a_person(tmp_path):
    console = subprocess.Popen([sys.executable, '-m', 'safety_tools', 'operator'],
                               stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True)
    try:
        with RosHarness() as harness:
            node = harness.add(rclpy.create_node('robot', context=harness.context))
            client = node.create_client(OperatorRequest, 'operator_request')
            assert harness.spin_until(client.service_is_ready, timeout=20.0)
            future = client.call_async(OperatorRequest.Request(
                kind=OperatorRequest.Request.KIND_HELP, robot='imetro',
                mitigation='ask_human_intervention_to_proceed',
                question='The sample fell out of reach. May I go on?'))
            time.sleep(1.0)
            console.stdin.write('d too risky without the sample\n')
            console.stdin.flush()
            assert harness.spin_until(future.done, timeout=10.0)
            answer = future.result()
            assert answer.answer == OperatorRequest.Response.ANSWER_DENY
            assert not answer.automatic and answer.note == 'too risky without the sample'
        console.stdin.write('q\n')
        console.stdin.flush()
        output = console.communicate(timeout=10)[0]
        assert 'The sample fell out of reach' in output and 'sent: deny' in output
        assert console.returncode == 0, output
    finally:
        if console.poll() is None:
            console.kill()
