"""The cell's models and the shipped experiences travel in the wheel as package data.

They stay at the top of the source tree (``models/``, ``experiences/``); the mapping below
puts them at ``twin/models`` and ``twin/experiences`` inside a built package, where
``twin.package_data`` finds them. Everything else is in pyproject.toml.
"""

from setuptools import find_packages, setup

setup(
    packages=find_packages(include=["twin", "twin.*"]) + ["twin.models", "twin.experiences"],
    package_dir={"twin.models": "models", "twin.experiences": "experiences"},
)
