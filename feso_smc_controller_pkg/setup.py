from glob import glob

from setuptools import find_packages, setup

package_name = 'feso_smc_controller_pkg'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/config', glob('config/*.yaml')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Heli FESO-SMC maintainers',
    maintainer_email='maintainers@heli-feso-smc.dev',
    description='FESO-SMC / SMC flight controllers: core library and nodes.',
    license='Apache-2.0',
    tests_require=['pytest'],
    entry_points={
        'console_scripts': [
            'position_controller = feso_smc_controller_pkg.controller_node:main_position',
            'attitude_controller = feso_smc_controller_pkg.controller_node:main_attitude',
        ],
    },
)
