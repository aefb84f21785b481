from glob import glob

from setuptools import setup

package_name = 'skypilot_localization'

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
    description='Skypilot radar_localizer node: scan-to-SDF localization (thin adapter over the skypilot core).',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'radar_localizer = skypilot_localization.radar_localizer_node:main',
            'radar_sim = skypilot_localization.radar_sim_node:main',
            'sih_truth = skypilot_localization.sih_truth_node:main',
        ],
    },
)
