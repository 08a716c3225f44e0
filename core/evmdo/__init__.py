"""evmdo: multidisciplinary design optimisation of electric race cars by Analytical Target Cascading."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("evmdo")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0.0.0"
