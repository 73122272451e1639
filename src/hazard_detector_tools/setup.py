from setuptools import find_packages, setup

package_name = 'hazard_detector_tools'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='HRRT safety maintainers',
    maintainer_email='maintainers@hrrt-safety.dev',
    description='Offline tooling of the hazard detector: labelled renders, detect-eval, YOLO training.',
    license='Apache-2.0',
)
