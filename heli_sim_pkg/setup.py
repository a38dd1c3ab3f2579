from glob import glob

from setuptools import find_packages, setup

package_name = 'heli_sim_pkg'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/config', glob('config/*.yaml') + glob('config/*.xml')),
        ('share/' + package_name + '/scenarios', glob('scenarios/*.yaml')),
        # campaign specs, training sets and their scenarios (relative paths between them kept)
        ('share/' + package_name + '/campaigns', glob('campaigns/*.yaml')),
        ('share/' + package_name + '/campaigns/scenarios', glob('campaigns/scenarios/*.yaml')),
        ('share/' + package_name + '/campaigns/train', glob('campaigns/train/*.yaml')),
        ('share/' + package_name + '/launch', glob('launch/*.launch.py')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Heli FESO-SMC maintainers',
    maintainer_email='maintainers@heli-feso-smc.dev',
    description='6-DOF helicopter plant, simulator and disturbance nodes, scenarios.',
    license='Apache-2.0',
    tests_require=['pytest'],
    entry_points={
        'console_scripts': [
            'heli_sim = heli_sim_pkg.nodes.heli_sim_node:main',
            'disturbance = heli_sim_pkg.nodes.disturbance_node:main',
            'recorder = heli_sim_pkg.nodes.recorder_node:main',
            'composed = heli_sim_pkg.nodes.composed_node:main',
        ],
    },
)
