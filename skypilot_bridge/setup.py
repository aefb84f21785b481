from glob import glob

from setuptools import setup

package_name = 'skypilot_bridge'

setup(
    name=package_name,
    version='0.1.0',
    packages=[package_name],
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/launch', glob('launch/*.py')),
        ('share/' + package_name + '/config', glob('config/*.yaml')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    extras_require={'test': ['pytest']},  # colcon test runs test/ with pytest (the setuptools pinned here no longer knows tests_require)
    maintainer='Skypilot developers',
    maintainer_email='dev@skypilot-robotics.org',
    description='Skypilot mavlink_bridge node: PX4 over MAVLink (thin adapter over the skypilot core).',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'mavlink_bridge = skypilot_bridge.mavlink_bridge_node:main',
        ],
    },
)
