"""Plan values (domain layer): the moves a planner proposes, the steps, refusals.

One ``Move`` (an object's goal pose and support) is what planners propose, what the
verifier checks, what motion plans and what the plan result reports (``twin.result``);
``MovedAside`` is a move of a bystander out of the way, with the reason.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

from twin.relations import Relation
from twin.scene import Pose2, Scene


@dataclass(frozen=True)
class Move:
    """An object's move: its goal pose and what it ends on."""

    # Object id (may be unknown when an LLM invented it: verification says so).
    id: str
    # Goal pose in the table frame T.
    pose: Pose2
    # Id of the support it is put on, or None for the table.
    on: str | None = None

    def to_json(self) -> dict[str, Any]:
        return {"id": self.id, "to": self.pose.to_list(), "on": self.on}


@dataclass(frozen=True)
class MovedAside(Move):
    """A bystander moved out of the way before the step's own moves (SPEC "Making room")."""

    # Why it had to move, in words (what it was in the way of).
    why: str = ""

    def to_json(self) -> dict[str, Any]:
        return {"id": self.id, "to": self.pose.to_list(), "why": self.why, "on": self.on}


@dataclass(frozen=True)
class Finding:
    """What a failed check found, as data: planners and making room read these fields,
    never the check's words (``CheckOutcome.detail`` is for people and LLM prompts)."""

    # The object picked or placed when the check failed (None: the step as a whole).
    object_id: str | None = None
    # What went wrong: "fit" (no grasp holds it), "reach" (IK), "collision", "margin"
    # (the robot would come nearer a neighbour than the cell's measured position error:
    # read as a collision with it), "slides" (a stack does not stand), ...
    reason: str | None = None
    # "pick" or "place" (None where it does not apply).
    phase: str | None = None
    # The keyframe that failed ("grasp", "place"), or None.
    keyframe: str | None = None
    # What is hit: an object id, "table", "arm:<link>", "gripper:<link>" or "camera".
    obstacle: str | None = None
    # What of the robot hits it: "gripper:<link>", "arm:<link>", "camera", "carried:<id>".
    robot_part: str | None = None
    # Numbers the check measured, (name, value) in SI units ("slide_m", "turn_deg").
    numbers: tuple[tuple[str, float], ...] = ()

    @property
    def blocking(self) -> tuple[str, ...]:
        """The objects in the way (an obstacle that is an object), for making room."""
        o = self.obstacle
        if o is None or o in ("table", "camera") or ":" in o:
            return ()
        return (o,)

    @property
    def hits(self) -> bool:
        """Whether the robot hit something (a collision) or would come nearer it than the
        cell's measured position error allows (a margin): both read the same by planners."""
        return self.reason in ("collision", "margin")

    @property
    def open_gripper_hit(self) -> bool:
        """Whether the open gripper hit a neighbour at a pick: closing along the other axis
        may clear it."""
        if not self.hits:
            return False
        return (self.robot_part or "").startswith("gripper:") or (
            self.phase == "pick" and bool(self.blocking)
        )


@dataclass(frozen=True)
class ParsedClause:
    """One clause of an instruction ("..., then ...") as the offline parser read it."""

    # The clause's text.
    text: str
    # The relations that must hold after the step (empty when none could be parsed).
    relations: tuple[Relation, ...] = ()
    # Ids of the objects the clause moves.
    moved: tuple[str, ...] = ()
    # Why the clause could not be understood, or None.
    error: str | None = None
    # Words read past, for the reading said back ("ikea" of "the ikea mug": one mug).
    ignored: tuple[str, ...] = ()
    # References the clause's words also name among what it moves ("arrange the mugs so the
    # white one is left of the black one": the black mug): a planner may move them too where
    # the relation needs it (SPEC "Making room": they are no bystanders).
    movable_references: tuple[str, ...] = ()
    # Bystanders the instruction's words allow to move aside ("you may move the knife"), and
    # whether they allow any ("move whatever is in the way"): making room may move them
    # even where only the RG2's margins are in the way, as a task's may_move (SPEC).
    may_move_aside: tuple[str, ...] = ()
    may_move_any: bool = False


@dataclass(frozen=True)
class ParsedInstruction:
    """A whole instruction, split into clauses."""

    text: str
    clauses: tuple[ParsedClause, ...]


@dataclass(frozen=True)
class StepProposal:
    """What a planner proposes for one clause."""

    # The clause this step carries out.
    clause: str
    # Goal poses of the objects it moves.
    placements: tuple[Move, ...]
    # The relations the planner meant to satisfy (its own reading, or the parser's).
    relations: tuple[Relation, ...] = ()
    # Id of the experience used as the template, if any.
    reference: str | None = None
    # Free text from the planner (an LLM's reasoning, the template used).
    notes: str = ""
    # Bystanders moved aside first, in order, to make room for the placements.
    moved_aside: tuple[MovedAside, ...] = ()

    @property
    def executed(self) -> tuple[Move, ...]:
        """Every pick-and-place of the step in execution order: moved-aside ones first."""
        return (*self.moved_aside, *self.placements)

    @property
    def aside_ids(self) -> tuple[str, ...]:
        """Ids of the bystanders moved aside."""
        return tuple(a.id for a in self.moved_aside)


@dataclass(frozen=True)
class Refusal:
    """A planner's or verifier's refusal, with a reason a user can act on."""

    reason: str
    # Bystanders the words do not name that a direct way needs out of the way only by the
    # RG2's margins, not the SPEC's geometry: moving them aside would make room, if the user
    # allows it (SPEC "Making room").
    needs_aside: tuple[str, ...] = ()


@dataclass(frozen=True)
class StepRequest:
    """Everything a planner is given to propose one step."""

    # The scene before this step.
    scene: Scene
    # The clause's text.
    clause: str
    # The whole instruction (for LLM prompts of sequential instructions).
    instruction: str
    # The parser's reading of the clause (relations may be empty).
    parsed: ParsedClause
    # The retrieved experience used as template, or None (no-reference ablation).
    reference: object | None = None
    # Reasons earlier rounds failed verification, oldest first, in words (for LLM prompts).
    feedback: Sequence[str] = field(default_factory=tuple)
    # What each earlier round's failed checks found, as data, oldest round first (one
    # tuple per round, aligned with feedback): what the planners and making room read.
    findings: Sequence[tuple[Finding, ...]] = field(default_factory=tuple)
    # Whether bystanders may be moved aside to make room (False: refuse, naming them).
    make_room: bool = True
    # Objects earlier steps of the same instruction placed: part of the user's request
    # like the clause's own objects, so never moved aside to make room.
    placed_earlier: Sequence[str] = field(default_factory=tuple)


class StepPlanner(Protocol):
    """A placement planner: offline template transfer, an LLM, or a baseline."""

    # Short name for reports ("offline", "anthropic:claude-...", "random").
    name: str

    def propose(self, request: StepRequest) -> StepProposal | Refusal: ...
