
from setuptools import find_packages, setup

package_name = 'trajectory_pkg'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Heli FESO-SMC maintainers',
    maintainer_email='maintainers@heli-feso-smc.dev',
    description='Reference trajectories and the trajectory node.',
    license='Apache-2.0',
    tests_require=['pytest'],
    entry_points={
        'console_scripts': [
            'trajectory = trajectory_pkg.trajectory_node:main',
        ],
    },
)
