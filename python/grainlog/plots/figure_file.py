"""Saving a figure whole or not at all: into a temporary beside its file,
renamed over it, so that a plot killed midway leaves no half PNG under the
figure's name (the C++ programs write their tables the same way)."""
import os


def save_figure(fig, path, dpi):
    """``fig.savefig(path, dpi=dpi)``, published by a rename."""
    path = os.fspath(path)
    temporary = f"{path}.tmp-{os.getpid()}"
    root, ext = os.path.splitext(path)
    try:
        fig.savefig(temporary, dpi=dpi, format=ext.lstrip(".") or None)
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)
