"""`hrrt operator`: a terminal for the operator beside a running graph.

It prints every new safety report, and serves `operator_request`: when the robot asks for
help or supervision, the question is shown and the operator types an answer (a = approve,
d = deny, t = take over, optionally followed by a note). `h` hands control back after a take
over and `r` restarts an ended task; `q` quits.

Threading: a MultiThreadedExecutor spins in a background thread. The service callback runs in
its own callback group and waits for the typed answer; that wait is the point of this tool,
and it blocks only the operator's terminal, never the robot, whose executor calls the service
asynchronously and times out into a safe hold on its own.
"""
from __future__ import annotations

import queue
import sys
import threading

ANSWER_KEYS = {'a': 'approve', 'd': 'deny', 't': 'take_over'}
HELP = ('commands: a [note] approve, d [note] deny, t [note] take over, '
        'h hand back, r restart, q quit')


def run(stdin=sys.stdin, stdout=sys.stdout, answer_timeout: float = 600.0) -> int:
    """Run the operator console until `q` or end of input; return the exit code."""
    import rclpy
    from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
    from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
    from std_srvs.srv import Trigger

    from safety_common import qos
    from safety_interfaces.msg import SafetyReport
    from safety_interfaces.srv import OperatorRequest

    codes = {'approve': OperatorRequest.Response.ANSWER_APPROVE,
             'deny': OperatorRequest.Response.ANSWER_DENY,
             'take_over': OperatorRequest.Response.ANSWER_TAKE_OVER}
    levels = {0: 'OK', 1: 'WARN', 2: 'ERROR', 3: 'STALE'}
    answers: queue.Queue[tuple[str, str]] = queue.Queue()
    waiting = threading.Event()

    def say(text: str) -> None:
        print(text, file=stdout, flush=True)

    rclpy.init()
    node = rclpy.create_node('hrrt_operator')
    last = {'sequence': None}

    def on_report(msg) -> None:
        if msg.sequence != last['sequence']:
            last['sequence'] = msg.sequence
            say(f'[report #{msg.sequence} {levels.get(msg.level, msg.level)}] {msg.summary}')

    def on_request(request, response):
        kind = {0: 'HELP', 1: 'SUPERVISION', 2: 'TAKE OVER'}.get(request.kind, '?')
        say(f'\n>>> {request.robot} asks for {kind} ({request.mitigation}):\n    '
            f'{request.question}\n    answer: a(pprove) / d(eny) / t(ake over) [note]')
        waiting.set()
        try:
            answer, note = answers.get(timeout=answer_timeout)
        except queue.Empty:
            answer, note = 'deny', f'no answer typed within {answer_timeout:.0f} s'
        waiting.clear()
        response.answer, response.automatic, response.note = codes[answer], False, note
        say(f'    sent: {answer}' + (f' ({note})' if note else ''))
        return response

    node.create_subscription(SafetyReport, 'safety_report', on_report, qos.LATCHED)
    node.create_service(OperatorRequest, 'operator_request', on_request,
                        callback_group=MutuallyExclusiveCallbackGroup())
    triggers = {'h': node.create_client(Trigger, 'task_executor/hand_back'),
                'r': node.create_client(Trigger, 'task_executor/restart')}
    executor = MultiThreadedExecutor(num_threads=2)
    executor.add_node(node)
    stop = threading.Event()

    def spin() -> None:
        while not stop.is_set() and rclpy.ok():
            try:
                executor.spin_once(timeout_sec=0.1)
            except ExternalShutdownException:
                return

    spinner = threading.Thread(target=spin, daemon=True)
    spinner.start()
    say(f'hrrt operator: serving operator_request. {HELP}')
    try:
        for line in stdin:
            word, _, note = line.strip().partition(' ')
            key = word[:1].lower()
            if key == 'q':
                break
            if key in ANSWER_KEYS:
                if waiting.is_set():
                    answers.put((ANSWER_KEYS[key], note.strip()))
                else:
                    say('no open request')
            elif key in triggers:
                client = triggers[key]
                if not client.wait_for_service(timeout_sec=2.0):
                    say('task_executor is not reachable')
                    continue
                future = client.call_async(Trigger.Request())
                done = threading.Event()
                future.add_done_callback(lambda _f: done.set())
                done.wait(5.0)
                say(future.result().message if future.done() else 'no reply from task_executor')
            elif key:
                say(HELP)
    except KeyboardInterrupt:
        pass
    finally:
        # A request still open is denied, so its callback thread returns. The spinner is
        # joined before anything is destroyed: a thread left inside rcl at interpreter exit
        # aborts the process ("terminate called without an active exception").
        if waiting.is_set():
            answers.put(('deny', 'the operator console quit'))
        stop.set()
        spinner.join(timeout=5.0)
        executor.shutdown(timeout_sec=5.0)
        node.destroy_node()
        rclpy.try_shutdown()
    return 0
