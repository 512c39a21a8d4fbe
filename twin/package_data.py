"""Where the package's data lives: the cell's models and the shipped experiences.

In the source tree (a checkout, an editable install, ``PYTHONPATH`` set to it) they are the
project's ``models/`` and ``experiences/`` folders beside the ``twin`` package. A wheel
carries them as package data inside it, ``twin/models`` and ``twin/experiences`` (setup.py
maps the folders there), read through ``importlib.resources``.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

MODELS = "models"
EXPERIENCES = "experiences"


def data_dir(name: str) -> Path:
    """The folder ``name`` (``models`` or ``experiences``) of this install."""
    packaged = resources.files("twin") / name
    if packaged.is_dir():
        # A regular install on a file system: the Traversable is a Path already.
        return Path(str(packaged))
    return Path(__file__).resolve().parent.parent / name
