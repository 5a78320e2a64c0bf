"""The package's dependencies, numpy and h5py, always listed. Debian's
python3-h5py installs h5py under the distribution name
h5py._debian_h5py_serial, which pip does not take for h5py: with Debian's
packages (and no PyPI), install with --no-deps (docs/python.md)."""
from setuptools import setup

setup(install_requires=["numpy", "h5py"])
