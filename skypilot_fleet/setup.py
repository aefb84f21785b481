from setuptools import setup

package_name = 'skypilot_fleet'

setup(
    name=package_name,
    version='0.1.0',
    packages=[package_name],
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='Skypilot developers',
    maintainer_email='dev@skypilot-robotics.org',
    description='Several drones over one field: the fleet_coordinator node (a thin adapter over skypilot.fleet).',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'fleet_coordinator = skypilot_fleet.coordinator_node:main',
            'fleet_demo = skypilot_fleet.fleet_demo:main',
        ],
    },
)
