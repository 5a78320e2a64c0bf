"""The package's version: the one of the C++ programs, read from the VERSION
file beside this module (CMake's project version reads the same file)."""
import os

with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "VERSION"), encoding="ascii") as _f:
    __version__ = _f.read().strip()
