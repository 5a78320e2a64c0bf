"""docs/python.md's worked example runs as written, on a log made as the
demo makes runs/quick, with the package as it is imported here (installed
or from the source tree)."""
import os
import subprocess
import sys

import grainlog
from conftest import source_dir


def test_the_worked_example_runs_as_written(log_dir, tmp_path):
    text = open(os.path.join(source_dir(), "docs", "python.md")).read()
    example = text.split("## Figure 2")[1].split("```python\n")[1].split("```")[0]
    assert '"runs/quick"' in example
    example = example.replace('"runs/quick"', repr(log_dir))
    package_root = os.path.dirname(os.path.dirname(os.path.abspath(grainlog.__file__)))
    env = dict(os.environ, PYTHONPATH=package_root)
    done = subprocess.run([sys.executable, "-c", example], cwd=str(tmp_path), capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    assert "slip onsets; tau_c =" in done.stdout
    assert os.path.getsize(os.path.join(str(tmp_path), "figure2_python.png")) > 10000


def test_the_api_example_runs_as_written(log_dir, reanalyze, tmp_path):
    """The API block, on the short log for runs/quick and on the committed
    summaries, after the chi4 command its comment gives."""
    import glob
    from conftest import run
    text = open(os.path.join(source_dir(), "docs", "python.md")).read()
    example = text.split("## The API")[1].split("```python\n")[1].split("```")[0]
    assert '"runs/quick"' in example and "results/fast_prepare/n2500/" in example
    os.symlink(os.path.join(source_dir(), "results"), str(tmp_path / "results"))
    summaries = sorted(glob.glob(os.path.join(str(tmp_path), "results", "fast_prepare", "n2500", "*.h5")))
    run(reanalyze, "chi4", *summaries, "--out", str(tmp_path / "runs" / "chi4"))
    example = example.replace('"runs/quick"', repr(log_dir)).replace('"runs/quick/final.h5"',
                                                                     repr(os.path.join(log_dir, "final.h5")))
    package_root = os.path.dirname(os.path.dirname(os.path.abspath(grainlog.__file__)))
    env = dict(os.environ, PYTHONPATH=package_root)
    done = subprocess.run([sys.executable, "-W", "error", "-c", example], cwd=str(tmp_path), capture_output=True,
                          text=True, env=env)
    assert done.returncode == 0, done.stderr
