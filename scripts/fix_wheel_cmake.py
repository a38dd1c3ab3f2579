#!/usr/bin/env python3
"""Point the ROS 2 wheels' exported CMake include paths at this interpreter.

The PyPI ROS 2 wheels were built in a manylinux container: their exported targets
``*__rosidl_generator_py`` name ``/opt/python/cp311-cp311/include/python3.11`` and that
container's numpy include directory.  CMake's generate step refuses targets whose include
directories do not exist, so a package that depends on std_msgs & co. cannot be built until
those paths name this interpreter's own.  Idempotent: rewrites only paths that do not exist.

Usage: fix_wheel_cmake.py PREFIX   (PREFIX is the venv, i.e. $VIRTUAL_ENV)
"""
import pathlib
import re
import sys
import sysconfig

import numpy


def main(prefix):
    py_inc = sysconfig.get_paths()['include']
    np_inc = numpy.get_include()
    pattern = re.compile(r'/opt/python/[^;"\s]*')
    changed = 0
    for path in pathlib.Path(prefix, 'share').glob('*/cmake/*.cmake'):
        text = path.read_text()
        if '/opt/python/' not in text:
            continue

        def repl(match):
            old = match.group(0)
            if 'numpy' in old:
                return np_inc
            if '/include/' in old:
                return py_inc
            return old

        new = pattern.sub(repl, text)
        if new != text:
            path.write_text(new)
            changed += 1
    print(f'fix_wheel_cmake: {changed} CMake export file(s) pointed at {py_inc} and {np_inc}')


if __name__ == '__main__':
    if len(sys.argv) != 2:
        sys.exit('usage: fix_wheel_cmake.py PREFIX')
    main(sys.argv[1])
