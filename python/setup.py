"""The package's dependencies, numpy and h5py. Debian's python3-h5py
installs h5py under the distribution name h5py._debian_h5py_serial, which
pip does not take for h5py: where an h5py is importable already, it
satisfies the dependency and is not asked of pip again (pip cannot reach
PyPI on machines that have Debian's packages only)."""
from setuptools import setup


def requirements():
    needed = ["numpy"]
    try:
        import h5py  # noqa: F401
    except ImportError:
        needed.append("h5py")
    return needed


setup(install_requires=requirements())
