from glob import glob

from setuptools import setup

package_name = 'skypilot_bringup'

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
    description='Launch files for the Skypilot graph and the simulated coverage mission.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'mission_demo = skypilot_bringup.mission_demo:main',
            'coverage_executive = skypilot_bringup.coverage_executive:main',
            'coverage_search = skypilot_bringup.coverage_client:main',
            'bag_play = skypilot_bringup.bag_tools:play_main',
            'bag_record = skypilot_bringup.bag_tools:record_main',
            'skypilot_launch = skypilot_bringup.launch_runner:main',
        ],
    },
)
