"""Build the hrrt package (pip and colcon ament_python both use this file)."""

from setuptools import find_packages, setup

PACKAGE = "hrrt"

setup(
    name=PACKAGE,
    version="0.1.0",
    description=(
        "HRRT safety library: hazard knowledge, risk math and the risk mitigating "
        "action-utility model (RMAUM)."
    ),
    maintainer="HRRT safety maintainers",
    maintainer_email="maintainers@hrrt-safety.dev",
    license="Apache-2.0",
    python_requires=">=3.10",
    packages=find_packages(exclude=["test", "test.*"]),
    package_data={PACKAGE: ["environments/*.yaml", "dialogue/*.yaml", "py.typed"]},
    include_package_data=False,
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
    ],
    install_requires=["numpy", "pyyaml", "scikit-learn"],
    extras_require={"cards": ["matplotlib"], "test": ["pytest"]},
    zip_safe=False,
    entry_points={"console_scripts": ["hrrt = hrrt.cli:main"]},
)
