from glob import glob

from setuptools import setup

package_name = 'skypilot_view'

setup(
    name=package_name,
    version='0.1.0',
    packages=[package_name],
    # the console page: plain files, no build step, no CDN (works offline on a field laptop)
    package_data={package_name: ['static/*']},
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/static', glob('skypilot_view/static/*')),
    ],
    install_requires=['setuptools'],
    zip_safe=False,
    maintainer='Skypilot developers',
    maintainer_email='dev@skypilot-robotics.org',
    description='The live view: Foxglove WebSocket server and the operator console page.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'live_view = skypilot_view.live_view_node:main',
        ],
    },
)
