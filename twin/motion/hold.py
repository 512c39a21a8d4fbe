"""Can the RG2's grip hold an object up? Friction against weight, before any planning.

Each pad presses with the cell's grip force F (models/cell.yaml ``gripper.force_n``);
friction between pad and object (the object's coefficient combined with the pads', as
Drake combines them: ``twin.materials.pair_friction``) carries at most mu * 2F. A grasp is
verified only when that is at least the object's weight times ``gripper.hold_margin``
(the lift's acceleration, a grasp not quite level). A grasp off the centre of mass must
also resist the weight's torque about the closing axis: the pads' patches resist
twisting up to mu * 2F * PAD_TORSION_RADIUS_M. Both are what the simulation then does.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from twin.cell import load_cell_config
from twin.materials import object_friction, object_mass, pair_friction
from twin.scene import ObjectState

# Standard gravity, m/s^2.
GRAVITY = 9.81
# The lever arm of the pads' torsional friction: the torque a pressed pair of pads resists
# about the closing axis is mu * 2F times this, metres. Measured in the twin's simulation
# (hydroelastic pads, a 240 x 30 x 30 mm plank of friction 0.5 held 96 mm off its centre
# with 20 N, /tmp-style script in benchmarks/grip.py's "off-centre" cases): 0.2 kg held,
# 0.3 kg turned 29 deg, so the lever lies between 0.0071 and 0.0106 m; with the hold
# margin, 0.008 m verifies at most 0.14 N m there, below the 0.19 N m seen held.
PAD_TORSION_RADIUS_M = 0.008


@dataclass(frozen=True)
class HoldCheck:
    """Friction against weight for one grasp of one object (all in SI units)."""

    object_id: str
    mass_kg: float
    # The pad-object Coulomb coefficient (combined).
    friction: float
    # The force each pad presses with, N.
    force_n: float
    # The factor the weight must be carried with.
    margin: float
    # How far the grasp is from the object's centre along the pads, metres.
    offset_m: float = 0.0

    @property
    def weight_n(self) -> float:
        return self.mass_kg * GRAVITY

    @property
    def carry_n(self) -> float:
        """The most friction carries: mu * 2F."""
        return self.friction * 2.0 * self.force_n

    @property
    def torque_nm(self) -> float:
        """The weight's torque about the closing axis."""
        return self.weight_n * abs(self.offset_m)

    @property
    def torsion_nm(self) -> float:
        """The most torque the pads resist."""
        return self.carry_n * PAD_TORSION_RADIUS_M

    @property
    def lifts(self) -> bool:
        return self.carry_n >= self.weight_n * self.margin

    @property
    def ok(self) -> bool:
        return self.lifts and self.torsion_nm >= self.torque_nm * self.margin

    def describe(self) -> str:
        if not self.lifts:
            return (
                f"the RG2 cannot hold '{self.object_id}': its {self.mass_kg:.2f} kg weigh "
                f"{self.weight_n:.1f} N and friction {self.friction:.2f} with {self.force_n:.0f} N "
                f"per pad carries {self.carry_n:.1f} N ({self.margin:.1f}x the weight needs "
                f"{self.weight_n * self.margin:.1f} N); it would slip out of the fingers"
            )
        return (
            f"the RG2 cannot hold '{self.object_id}' {self.offset_m * 1000:.0f} mm off its "
            f"centre: its weight turns it with {self.torque_nm:.2f} N m and the pads resist "
            f"{self.torsion_nm:.2f} N m ({self.margin:.1f}x needs "
            f"{self.torque_nm * self.margin:.2f}); grasp it nearer the middle"
        )

    def to_json(self) -> dict[str, Any]:
        return {
            "id": self.object_id,
            "mass_kg": round(self.mass_kg, 3),
            "friction": round(self.friction, 3),
            "force_n": self.force_n,
            "margin": self.margin,
            "offset_m": round(self.offset_m, 4),
            "weight_n": round(self.weight_n, 2),
            "carry_n": round(self.carry_n, 2),
            "torque_nm": round(self.torque_nm, 3),
            "torsion_nm": round(self.torsion_nm, 3),
            "ok": self.ok,
        }


def hold_check(obj: ObjectState, cell=None, *, offset_m: float = 0.0) -> HoldCheck:
    """Friction against weight for a grasp of obj offset_m off its centre."""
    if cell is None:
        cell = load_cell_config()
    g = cell.gripper
    return HoldCheck(
        object_id=obj.id,
        mass_kg=object_mass(obj),
        friction=pair_friction(object_friction(obj), g.pad_friction),
        force_n=g.force_n,
        margin=g.hold_margin,
        offset_m=offset_m,
    )


def hold_problem(obj: ObjectState, cell=None) -> HoldCheck | None:
    """The failed check when no grasp (not even a centred one) can lift obj, else None."""
    check = hold_check(obj, cell)
    return None if check.ok else check
