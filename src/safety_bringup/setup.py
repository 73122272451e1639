from glob import glob

from setuptools import setup

package_name = 'safety_bringup'

setup(
    name=package_name,
    version='0.1.0',
    packages=[package_name],
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/launch', glob('launch/*.launch.py')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='HRRT safety maintainers',
    maintainer_email='maintainers@hrrt-safety.dev',
    description='Launch files of the HRRT safety graph.',
    license='Apache-2.0',
)
