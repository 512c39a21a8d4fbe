"""Mass and friction of scene objects: the SPEC's optional ``mass`` and ``friction``, or the
defaults of the object's label (one table, here).

``friction`` is the Coulomb coefficient of the object's surface. Drake combines the
coefficients of two touching surfaces as 2 a b / (a + b) (``pair_friction``); the grip
check of verification (``twin.motion.hold``) uses the same rule with the RG2 pads'
coefficient (models/cell.yaml ``gripper.pad_friction``), so what verification assumes is
what the simulator does.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

# Objects are twin.scene.ObjectState values; this module imports none of twin (twin.scene's
# ``estimated_mass`` reads it), so it sits in the domain's lowest layer.


@dataclass(frozen=True)
class Material:
    """What an object is made of, as far as holding and resting it goes."""

    # Density of the solid of its bounding shape, kg/m^3 (an effective one for hollow
    # things: a mug's solid cylinder is mostly air).
    density: float
    # Coulomb coefficient of its surface.
    friction: float


# The default of any label not listed: a vegetable-like 600 kg/m^3, a dry surface.
DEFAULT_MATERIAL = Material(density=600.0, friction=0.6)
# Label -> its material. Densities stay the default 600 kg/m^3 (the effective density the
# twin always assumed: the stability checks compare masses, and a fresh guess would move
# them); coefficients against rubber-like pads and a wooden table, rounded: smooth skins
# and glazes lower, wood and cardboard about 0.5-0.6, rubber and sponge high.
MATERIALS: dict[str, Material] = {
    **{
        label: Material(600.0, 0.5)
        for label in (
            "apple",
            "carrot",
            "cucumber",
            "eggplant",
            "lemon",
            "onion",
            "orange",
            "pear",
            "pepper",
            "potato",
            "tomato",
        )
    },
    **{
        label: Material(600.0, 0.4)
        for label in ("bottle", "bowl", "cup", "glass", "jar", "mug", "plate", "saucer", "tin")
    },
    **{label: Material(600.0, 0.5) for label in ("block", "box", "cube", "board", "plank")},
    **{label: Material(600.0, 1.0) for label in ("eraser", "sponge", "ball")},
}
# An object weighs at least this, kg (a density estimate of a thin thing is near nothing).
MIN_MASS_KG = 0.02


def material(obj) -> Material:
    """The material of obj's label (its last word: "small bowl" is a bowl), or the default."""
    label = obj.label.strip().lower()
    if label in MATERIALS:
        return MATERIALS[label]
    last = label.replace("_", " ").split()[-1] if label else ""
    return MATERIALS.get(last, DEFAULT_MATERIAL)


def solid_volume(obj) -> float:
    """Volume of the object's solid (box, elliptic cylinder or ellipsoid), m^3."""
    volume = obj.size[0] * obj.size[1] * obj.size[2]
    if obj.shape == "cylinder":
        volume *= math.pi / 4
    elif obj.shape == "ellipsoid":
        volume *= math.pi / 6
    return volume


def object_mass(obj) -> float:
    """Mass in kg: the scene's ``mass``, or the label's density times the solid's volume."""
    if obj.mass is not None:
        return obj.mass
    return max(MIN_MASS_KG, material(obj).density * solid_volume(obj))


def object_friction(obj) -> float:
    """Coulomb coefficient of obj's surface: the scene's ``friction``, or its label's."""
    if obj.friction is not None:
        return obj.friction
    return material(obj).friction


def pair_friction(a: float, b: float) -> float:
    """The coefficient of two touching surfaces as Drake combines them: 2ab / (a + b)."""
    return 0.0 if a + b <= 0 else 2.0 * a * b / (a + b)
