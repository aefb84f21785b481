from setuptools import setup

package_name = 'skypilot_common'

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
    extras_require={'test': ['pytest']},  # colcon test runs test/ with pytest (the setuptools pinned here no longer knows tests_require)
    maintainer='Skypilot developers',
    maintainer_email='dev@skypilot-robotics.org',
    description='QoS profiles and diagnostics shared by the Skypilot nodes.',
    license='Apache-2.0',
)
