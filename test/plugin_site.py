"""Install a plugin project (a pyproject.toml with ``[project.entry-points]``) into a temporary
site directory, as a wheel install lays it out: the package's files plus a ``*.dist-info`` with
METADATA and entry_points.txt, so importlib.metadata finds its entry points on PYTHONPATH.

(pip needs the ``wheel`` package to build a setuptools project here, which the venv does not
have, and the shared venv must not be changed: docs/testing.md.)"""

import shutil
import tomllib
from pathlib import Path

WS = Path(__file__).resolve().parents[1]
EXAMPLE = WS / 'examples' / 'heli_example_controller'


def install(project_dir, target):
    """Lay ``project_dir``'s packages and metadata into ``target`` (created); returns target."""
    project_dir, target = Path(project_dir), Path(target)
    meta = tomllib.loads((project_dir / 'pyproject.toml').read_text())
    proj = meta['project']
    target.mkdir(parents=True, exist_ok=True)
    for pkg in meta['tool']['setuptools']['packages']:
        shutil.copytree(project_dir / pkg, target / pkg,
                        ignore=shutil.ignore_patterns('__pycache__', '*.pyc'))
    dist = target / f"{proj['name'].replace('-', '_')}-{proj['version']}.dist-info"
    dist.mkdir()
    (dist / 'METADATA').write_text(f"Metadata-Version: 2.1\nName: {proj['name']}\n"
                                   f"Version: {proj['version']}\nSummary: {proj['description']}\n")
    lines = []
    for group, eps in proj.get('entry-points', {}).items():
        lines.append(f'[{group}]')
        lines += [f'{name} = {value}' for name, value in eps.items()]
    (dist / 'entry_points.txt').write_text('\n'.join(lines) + '\n')
    (dist / 'INSTALLER').write_text('heli-testbed-tests\n')
    return target
