"""The controller nodes as ROS users meet them: parameters over the parameter services."""
import json
import pathlib

WS = pathlib.Path(__file__).resolve().parents[1]

CLIENT = r'''
import json, sys, time
import rclpy
from rclpy.node import Node
from rclpy.parameter import Parameter
from rcl_interfaces.srv import GetParameters, SetParameters
rclpy.init()
n = Node('param_test_client')
target = sys.argv[1]
setc = n.create_client(SetParameters, f'/{target}/set_parameters')
getc = n.create_client(GetParameters, f'/{target}/get_parameters')
assert setc.wait_for_service(timeout_sec=30.0), 'no parameter service'
def call(client, req):
    fut = client.call_async(req)
    rclpy.spin_until_future_complete(n, fut, timeout_sec=10.0)
    return fut.result()
out = {}
for name, value in json.loads(sys.argv[2]):
    req = SetParameters.Request(parameters=[Parameter(name, value=value).to_parameter_msg()])
    res = call(setc, req).results[0]
    out[f'{name}={value}'] = [res.successful, res.reason]
req = GetParameters.Request(names=['position_rate_hz', 'controller_type', 'velocity.b0'])
vals = call(getc, req).values
out['get'] = [vals[0].double_value, vals[1].string_value, list(vals[2].double_array_value)]
print('RESULT ' + json.dumps(out), flush=True)
'''


def test_rates_are_checked_at_run_time_and_gains_are_read_only(ros_env, procs, tmp_path):
    node = procs.start('pos', ['bash', WS / 'scripts' / 'start_position_controller.sh', '--ros-args',
                               '-p', 'controller_type:=smc', '-p', 'gains:=tuned6'], ros_env)
    sets = [['position_rate_hz', 77.0], ['position_rate_hz', 50.0], ['velocity.b0', [1.0, 1.0, 1.0]]]
    client = procs.python('client', ['-c', CLIENT, 'position_controller', json.dumps(sets)], ros_env)
    client.wait(timeout=90)
    text = procs.output(client)
    assert node.poll() is None, procs.output(node)
    result = json.loads([ln for ln in text.splitlines() if ln.startswith('RESULT ')][-1][7:])
    ok, reason = result['position_rate_hz=77.0']
    assert not ok and 'whole number' in reason, reason      # 200/77 is no whole number of steps
    assert result['position_rate_hz=50.0'][0] is True      # 200/50 = 4: accepted
    ok, reason = result['velocity.b0=[1.0, 1.0, 1.0]']
    assert not ok and 'read-only' in reason.lower(), reason
    rate, ctype, b0 = result['get']
    assert rate == 50.0 and ctype == 'smc' and len(b0) == 3 and b0 != [1.0, 1.0, 1.0]
    assert 'loop rebuilt' in procs.output(node)
