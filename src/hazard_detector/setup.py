from glob import glob

from setuptools import find_packages, setup

package_name = 'hazard_detector'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/config', glob('config/*.yaml')),
        # the YOLO detector lives in the repository's models/; install it with the node
        ('share/' + package_name + '/models',
         glob('../../models/detector/*.onnx') + glob('../../models/detector/*.json')),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='HRRT safety maintainers',
    maintainer_email='maintainers@hrrt-safety.dev',
    description='Hazard detection from camera images for the HRRT safety graph.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'hazard_detector = hazard_detector.entry_points:hazard_detector',
        ],
    },
)
