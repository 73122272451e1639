from glob import glob

from setuptools import find_packages, setup

package_name = 'safety_reporter'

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
    description='Safety reports for the HRRT safety graph.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'safety_reporter = safety_reporter.entry_points:safety_reporter',
            'report_console = safety_reporter.entry_points:report_console',
            'auto_operator = safety_reporter.entry_points:auto_operator',
        ],
    },
)
