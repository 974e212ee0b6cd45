# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""``icepowertrain info``: versions, message types and the environment.

Exit status 0 when rclpy and the built ``icepowertrain_msgs`` import and agree
with the ``.msg`` files, 1 otherwise (then ``make setup`` is the usual fix).
"""
import importlib
import importlib.metadata as metadata
import json
import os
import sys

# distribution names to try for each reported package, first found wins
_DISTRIBUTIONS = {
    'rclpy': ('ros-jazzy-rclpy', 'ros-rclpy', 'rclpy'),
    'numpy': ('numpy',),
    'scipy': ('scipy',),
    'rosbags': ('rosbags',),
    'mcap': ('mcap',),
    'mcap-ros2-support': ('mcap-ros2-support',),
    'matplotlib': ('matplotlib',),
    'numba': ('numba',),
}
_ENV_VARS = ('ROS_DISTRO', 'ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE',
             'RMW_IMPLEMENTATION', 'AMENT_PREFIX_PATH')


def add_arguments(parser):
    """Add the options of ``icepowertrain info``."""
    parser.add_argument('--json', action='store_true', help='print one JSON object')


def _version(names):
    for name in names:
        try:
            return metadata.version(name)
        except metadata.PackageNotFoundError:
            continue
    return None


def _message_module_types(module):
    return sorted(n for n, v in vars(module).items()
                  if isinstance(v, type) and not n.startswith('_')
                  and hasattr(v, 'get_fields_and_field_types'))


def collect():
    """Return the report as a dict; ``report['ok']`` is the overall verdict."""
    from icepowertrain_ros import __version__
    from icepowertrain_ros.io import msgdefs

    report = {
        'icepowertrain_ros': __version__,
        'location': os.path.dirname(os.path.abspath(__file__)),
        'python': sys.version.split()[0],
        'executable': sys.executable,
        'venv': sys.prefix if sys.prefix != sys.base_prefix else None,
        'versions': {k: _version(v) for k, v in _DISTRIBUTIONS.items()},
        'environment': {k: os.environ.get(k) for k in _ENV_VARS},
        'problems': [],
    }
    problems = report['problems']

    try:
        directory = msgdefs.msg_dir()
        report['msg_dir'] = str(directory)
        report['msg_files'] = [p.stem for p in msgdefs.msg_files(directory)]
    except FileNotFoundError as exc:
        report['msg_dir'], report['msg_files'] = None, []
        problems.append(str(exc))

    try:
        store = msgdefs.load_typestore()
        ours = sorted(n for n in store.types if n.startswith(msgdefs.PACKAGE + '/'))
        report['typestore_types'] = ours
    except Exception as exc:  # noqa: BLE001 - any failure is reported, not raised
        report['typestore_types'] = []
        problems.append(f'rosbags typestore: {type(exc).__name__}: {exc}')

    try:
        import rclpy  # noqa: F401
        from rclpy.type_support import check_for_type_support
        from rclpy.utilities import get_rmw_implementation_identifier

        report['rmw'] = get_rmw_implementation_identifier()
        report['rclpy_import'] = True
    except Exception as exc:  # noqa: BLE001
        report['rclpy_import'] = False
        problems.append(f'rclpy does not import: {type(exc).__name__}: {exc}')

    try:
        module = importlib.import_module(msgdefs.PACKAGE + '.msg')
        built = _message_module_types(module)
        if report['rclpy_import']:
            for name in built:
                check_for_type_support(getattr(module, name))
        report['msgs_import'] = True
        report['msgs_built'] = built
        report['msgs_location'] = os.path.dirname(module.__file__)
        missing = sorted(set(report['msg_files']) - set(built))
        extra = sorted(set(built) - set(report['msg_files']))
        if missing or extra:
            problems.append('icepowertrain_msgs is out of date with the .msg files '
                            f'(not built: {missing}, no .msg: {extra}); run make setup')
    except Exception as exc:  # noqa: BLE001
        report['msgs_import'] = False
        report['msgs_built'] = []
        problems.append(f'{msgdefs.PACKAGE}.msg does not import: '
                        f'{type(exc).__name__}: {exc}; run make setup')
    report['ok'] = not problems
    return report


def _print(report):
    def line(key, value):
        print(f'{key + ":":<22} {value}')

    line('icepowertrain_ros', f"{report['icepowertrain_ros']} ({report['location']})")
    line('python', f"{report['python']} ({report['executable']})")
    line('venv', report['venv'] or '(not in a virtual environment)')
    for name, version in report['versions'].items():
        line(name, version or 'not installed')
    line('rmw', report.get('rmw', '-'))
    line('rclpy imports', 'yes' if report['rclpy_import'] else 'NO')
    line('icepowertrain_msgs.msg', 'imports' if report['msgs_import'] else 'DOES NOT IMPORT')
    if report['msgs_import']:
        line('  location', report['msgs_location'])
        line('  message types', ', '.join(report['msgs_built']) or '(none)')
    line('.msg folder', report['msg_dir'] or '(not found)')
    line('  .msg files', ', '.join(report['msg_files']) or '(none)')
    line('  rosbags typestore', f"{len(report['typestore_types'])} icepowertrain_msgs types")
    for key, value in report['environment'].items():
        if value is not None:
            line(key, value)
    for problem in report['problems']:
        print(f'problem: {problem}')
    print('status: ok' if report['ok'] else 'status: PROBLEMS (see above)')


def run(args):
    """Print the report; return 0 if everything needed imports and agrees."""
    report = collect()
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        _print(report)
    return 0 if report['ok'] else 1
