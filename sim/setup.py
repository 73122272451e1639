from glob import glob

from setuptools import find_packages, setup

package_name = 'safety_sim'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    # the MJCF scenes travel with the Python package so the ROS-free core finds them without ament
    package_data={package_name: ['scenes/*.xml']},
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/config', glob('config/*.yaml')),
        ('share/' + package_name + '/scenes', glob('safety_sim/scenes/*.xml')),
    ],
    install_requires=['setuptools'],
    zip_safe=False,
    maintainer='HRRT safety maintainers',
    maintainer_email='maintainers@hrrt-safety.dev',
    description='MuJoCo simulation of the iMETRO lunar-habitat testbed for the HRRT safety graph.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'sim_node = safety_sim.entry_points:sim_node',
        ],
    },
)
