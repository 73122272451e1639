"""An operator that answers requests from a policy file, for demos and unattended runs.

It serves `operator_request` (safety_interfaces/OperatorRequest) and marks every answer
automatic; the executor carries that into its status and the reporter into its reports. The
callback only looks the answer up in a table, so it never blocks.
"""
from __future__ import annotations

from pathlib import Path

import rclpy
from rclpy.node import Node

from safety_common.parameters import declare_all
from safety_common.run import run_node
from safety_interfaces.srv import OperatorRequest
from safety_reporter.operator_policy import load_policy
from safety_reporter.parameters import AUTO_OPERATOR_NODE_NAME, AUTO_OPERATOR_PARAMETERS

ANSWER_CODES = {'approve': OperatorRequest.Response.ANSWER_APPROVE,
                'deny': OperatorRequest.Response.ANSWER_DENY,
                'take_over': OperatorRequest.Response.ANSWER_TAKE_OVER}


def default_policy_file() -> Path:
    """Return the installed auto-answer policy."""
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory('safety_reporter')) / 'config' / \
        'auto_operator_policy.yaml'


class AutoOperatorNode(Node):
    """Answer operator requests automatically, from a policy."""

    def __init__(self, **node_options):
        super().__init__(AUTO_OPERATOR_NODE_NAME, **node_options)
        params = declare_all(self, AUTO_OPERATOR_PARAMETERS)
        path = params['policy_file'] or default_policy_file()
        self._policy = load_policy(path)  # a broken policy is a start-up error, not a guess
        self.get_logger().info(f'auto-answer policy {path}')
        self.create_service(OperatorRequest, 'operator_request', self._on_request)

    def _on_request(self, request, response):
        choice = self._policy.answer(request.kind, request.mitigation)
        response.answer = ANSWER_CODES[choice.answer]
        response.automatic = True
        response.note = choice.note
        self.get_logger().warning(f'answered {choice.answer} automatically to: '
                                  f'{request.question}')
        return response


def main(args=None) -> None:
    run_node(AutoOperatorNode, args)


if __name__ == '__main__':
    main()
