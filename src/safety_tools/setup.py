from glob import glob

from setuptools import find_packages, setup

package_name = 'safety_tools'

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
    maintainer='HRRT safety maintainers',
    maintainer_email='maintainers@hrrt-safety.dev',
    description='Bag record/play and the operator console of the HRRT safety graph.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'relay_node = safety_tools.entry_points:relay_node',
        ],
    },
)
