"""hxtube from Python: read sweep and run files into pandas/xarray, and run the kernel.

>>> import hxtube
>>> df = hxtube.read_points("fig7.h5")           # one row per sweep point, str columns
>>> df.attrs["units"]["zeta"]
>>> ds = hxtube.to_xarray("fig7.h5")             # one dimension per sweep axis
>>> r = hxtube.run("configs/case1.json")          # the run file read back
>>> df = hxtube.sweep("configs/fig7.json", out="fig7.h5", threads=2)

The readers need only h5py, pandas (and xarray for to_xarray); run and sweep need the compiled
module built with hxtube (CMake puts the package with it in build/python).
"""

from .reading import Run, attributes, parameter_columns, read_points, read_run, read_table, to_xarray

try:
    from .running import ConfigError, run, sweep
    from ._core import version
except ImportError as missing:  # the pure-Python readers, installed without the kernel
    _why = str(missing)

    def _no_kernel(*args, **kwargs):
        raise ImportError(f"hxtube's compiled module is not installed ({_why}); build hxtube with CMake and use "
                          "build/python (PYTHONPATH=build/python or pip install ./build/python)")

    run = sweep = _no_kernel
    ConfigError = ValueError
    version = None

__all__ = ["Run", "attributes", "parameter_columns", "read_points", "read_run", "read_table", "to_xarray",
           "run", "sweep", "ConfigError", "version"]
