"""HRRT safety library: hazard knowledge, risk math and the risk mitigating action-utility model.

The package is ROS-free; the ROS 2 nodes of the project import it.  Main entry points:

* :func:`hrrt.knowledge.load_environment` - validated hazard knowledge of an environment;
* :mod:`hrrt.risk` - hazard, state and threshold risk math;
* :class:`hrrt.rmaum.RmaumModel` - the RMAUM (train, save/load as JSON, ``decide``);
* ``hrrt`` console script (:mod:`hrrt.cli`).
"""

__version__ = "0.1.0"
