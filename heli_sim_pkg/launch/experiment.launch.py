"""ros2 launch heli_sim_pkg experiment.launch.py scenario:=NAME|FILE controller:=feso_smc [mode:=lockstep]
   [out:=DIR] [record:=true] [run_id:=ID]

The same graph as scripts/run_experiment.sh, for users with the ros2 CLI: the node parameters come
from heli_sim_pkg.run.experiment.node_parameters (one source for both). The simulator ends the run at the
scenario's duration; the launch then shuts the graph down (the recorder closes its bag on SIGINT).
The offline analysis is not run here: scripts/analyze_bag.py OUT/bag --out OUT/analysis.

As run_experiment.sh does, the run is tagged with a run id (default: a fresh one, printed;
``run_id:=''`` for none) and takes a domain lock (heli_sim_pkg.run.experiment.choose_domain): with
ROS_DOMAIN_ID unset, a free domain is claimed and set for every node; with it set, that
domain's lock is taken, and a domain held by another run on this machine refuses the launch
before any node starts. The launch process holds the lock until it exits.
"""
import os
import tempfile

from launch import LaunchDescription
from launch.actions import (DeclareLaunchArgument, EmitEvent, OpaqueFunction, RegisterEventHandler,
                            SetEnvironmentVariable)
from launch.event_handlers import OnProcessExit
from launch.events import Shutdown
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node


def _graph(context):
    from heli_sim_pkg.run.experiment import (choose_domain, graph_check_run_id, new_run_id,
                                             node_parameters, write_params_file)
    from heli_sim_pkg.world.scenario import load_scenario

    scenario = load_scenario(LaunchConfiguration('scenario').perform(context))
    controller = LaunchConfiguration('controller').perform(context)
    mode = LaunchConfiguration('mode').perform(context)
    record = LaunchConfiguration('record').perform(context).lower() in ('1', 'true', 'yes')
    out = LaunchConfiguration('out').perform(context) or tempfile.mkdtemp(prefix=f'{scenario.name}_')
    os.makedirs(out, exist_ok=True)
    given = LaunchConfiguration('run_id').perform(context)
    run_id = new_run_id() if given == 'new' else graph_check_run_id(given)
    # the launch's own environment (context.environment) holds the domain the nodes start in;
    # choose_domain claims or locks it (DomainInUse: refused, no node started)
    os.environ.pop('ROS_DOMAIN_ID', None)
    if context.environment.get('ROS_DOMAIN_ID'):
        os.environ['ROS_DOMAIN_ID'] = context.environment['ROS_DOMAIN_ID']
    domain = choose_domain(prog='launch')
    print(f'launch: {scenario.name} with {controller} ({mode}) on ROS_DOMAIN_ID={domain}'
          + (f', run id {run_id}' if run_id else ', untagged'), flush=True)
    params = node_parameters(scenario, controller, mode, os.path.join(out, 'bag'), record=record,
                             run_id=run_id)
    params_file = os.path.join(out, 'params.yaml')
    write_params_file(params, params_file)
    packages = {'heli_sim': 'heli_sim_pkg', 'disturbance': 'heli_sim_pkg', 'recorder': 'heli_sim_pkg',
                'trajectory': 'trajectory_pkg', 'position_controller': 'feso_smc_controller_pkg',
                'attitude_controller': 'feso_smc_controller_pkg'}
    nodes = {name: Node(package=pkg, executable=name, name=name, parameters=[params_file], output='screen')
             for name, pkg in packages.items() if record or name != 'recorder'}
    end = RegisterEventHandler(OnProcessExit(target_action=nodes['heli_sim'],
                                             on_exit=[EmitEvent(event=Shutdown(reason='run finished'))]))
    return [SetEnvironmentVariable('ROS_DOMAIN_ID', str(domain))] + list(nodes.values()) + [end]


def generate_launch_description():
    return LaunchDescription([
        DeclareLaunchArgument('scenario', default_value='paper_attitude_gust',
                              description='scenario name (run_experiment.sh --list) or YAML path'),
        DeclareLaunchArgument('controller', default_value='feso_smc',
                              description='smc, eso_smc or feso_smc'),
        DeclareLaunchArgument('mode', default_value='lockstep', description='lockstep or realtime'),
        DeclareLaunchArgument('out', default_value='', description='output directory (bag, params)'),
        DeclareLaunchArgument('record', default_value='true', description='start the recorder'),
        DeclareLaunchArgument('run_id', default_value='new',
                              description="run id tagging every message (new: a fresh one; '': none)"),
        OpaqueFunction(function=_graph),
    ])
