"""Clyde, a SIMNON-style simulation language for robot manipulators, from
Python (docs/python.md).

The package is the pybind11 extension clyde._clyde (Session, Run, Error,
SimulationError) re-exported under this name, and clyde.dask, parameter
sweeps on a Dask cluster (imported on demand: `import clyde.dask`, so that
`import clyde` needs neither Dask nor its start-up time).
"""
from ._clyde import Error, Run, Session, SimulationError

__all__ = ["Error", "Run", "Session", "SimulationError"]

# Shown and pickled as clyde.NAME, the name users import them by (a
# traceback prints `clyde.Error: ...`; an exception sent back from a Dask
# worker is unpickled by that name).
for _cls in (Error, Run, Session, SimulationError):
    _cls.__module__ = __name__
del _cls
