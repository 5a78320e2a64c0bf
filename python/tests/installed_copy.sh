#!/usr/bin/env bash
# The package's tests against an installed copy, as a user gets it: a fresh
# virtual environment that sees Debian's packages, `pip install
# --no-build-isolation --no-deps` of a copy of python/ (nothing fetched; the
# metadata's h5py is Debian's under another name), and the
# tests copied away from the source tree, run from elsewhere.
#   python/tests/installed_copy.sh WORK_DIR   (GRAINLOG_SIM, GRAINLOG_REANALYZE as for the tests)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
work=$1
rm -rf "$work"
mkdir -p "$work"
cp -r "$source_dir/python" "$work/package"
rm -rf "$work/package/build" "$work/package"/*.egg-info
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
"$work/venv/bin/pip" install --quiet --no-index --no-build-isolation --no-deps "$work/package"
cp -r "$here" "$work/tests"
cd "$work"
unset PYTHONPATH
"$work/venv/bin/python" -c "
import grainlog, sys
from importlib.metadata import requires
assert grainlog.__file__.startswith('$work/venv/'), grainlog.__file__
assert {'h5py', 'numpy'} <= set(requires('grainlog')), requires('grainlog')  # the metadata lists both
print('installed grainlog', grainlog.__version__, 'at', grainlog.__file__)"
GRAINLOG_SOURCE_DIR="$source_dir" "$work/venv/bin/python" -W ignore::DeprecationWarning -m pytest -q -p no:cacheprovider \
  --basetemp="$work/tmp" "$work/tests"
