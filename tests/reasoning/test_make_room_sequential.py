"""Making room in a sequential instruction never undoes an earlier step (SPEC "Making room").

What an earlier clause placed is part of the user's request, like the clause's own objects
and references: a later clause packs beside it or refuses, naming it, never moving it aside.
"""

import math
from dataclasses import replace

from tests.support import obj as _obj
from tests.support import offline_plan
from twin.plan import Refusal, StepProposal, StepRequest
from twin.reasoning import make_room
from twin.reasoning.instruction import parse_instruction
from twin.reasoning.llm_planner import in_the_way
from twin.reasoning.offline import OfflinePlanner
from twin.scene import Scene, Workspace

TWO_CLAUSES = "put the doll in the basket, then the ball in the basket"


def _toys(basket_size=(0.20, 0.18, 0.08)):
    """The language benchmark's toy table: a basket, a doll and a ball, plus bystanders."""
    objs = (
        _obj("basket", "box", basket_size, 0.20, 0.12, support=True, container=True),
        _obj("teddy", "ellipsoid", (0.10, 0.08, 0.12), -0.05, 0.15),
        _obj("ball", "ellipsoid", (0.07, 0.07, 0.07), 0.00, -0.12),
        _obj("doll", "ellipsoid", (0.12, 0.05, 0.04), -0.13, -0.01),
    )
    return Scene("toys", Workspace(0.70, 0.50), objs).settled()


def _plan(scene, text=TWO_CLAUSES, planner=None):
    return offline_plan(scene, text, planner=planner)


def _after_first_clause(scene):
    """The scene after the first clause, and the second clause's request without context."""
    first = _plan(scene, "put the doll in the basket")
    assert first.status == "ok", first.reason
    after = first.steps[-1].state
    clause = parse_instruction(TWO_CLAUSES, after).clauses[1]
    request = StepRequest(scene=after, clause=clause.text, instruction=TWO_CLAUSES, parsed=clause)
    return after, request


def test_without_the_earlier_steps_the_second_clause_would_take_the_doll_out():
    # The case the guard is for: on its own the second clause makes room by moving the doll.
    _, request = _after_first_clause(_toys())
    proposal = OfflinePlanner().propose(request)
    assert isinstance(proposal, StepProposal)
    assert "doll" in {a.id for a in proposal.moved_aside}


def test_the_second_clause_never_moves_aside_what_the_first_placed():
    _, request = _after_first_clause(_toys())
    out = OfflinePlanner().propose(replace(request, placed_earlier=("doll",)))
    assert isinstance(out, Refusal)
    assert "doll" in out.reason and "earlier step" in out.reason


def test_a_sequential_instruction_that_would_undo_its_first_step_is_refused():
    result = _plan(_toys())
    assert result.status == "refused"
    assert "doll" in result.reason and "earlier step" in result.reason
    assert not any(s.moved_aside for s in result.steps)


def test_where_it_fits_the_ball_goes_in_beside_the_doll():
    result = _plan(_toys(basket_size=(0.30, 0.26, 0.08)))
    assert result.status == "ok", result.reason
    first, second = result.steps
    assert "doll" not in {a.id for a in second.moved_aside}
    doll_before, doll_after = first.state.get("doll"), second.state.get("doll")
    assert doll_after.on == "basket"
    assert (
        math.hypot(doll_before.pose.x - doll_after.pose.x, doll_before.pose.y - doll_after.pose.y)
        < 1e-9
    )
    assert second.state.get("ball").on == "basket"


def test_an_earlier_placed_object_is_fixed_and_named_so_when_it_blocks():
    after, request = _after_first_clause(_toys())
    request = replace(request, placed_earlier=("doll", "not_here"))
    fixed = make_room.fixed_ids(request)
    assert {"doll", "ball", "basket"} <= fixed and "not_here" not in fixed
    assert "doll" not in make_room.movable(after, fixed=fixed)
    room = make_room.clear_pick(after, "ball", ["doll"], fixed=fixed, earlier=("doll",))
    assert isinstance(room, make_room.NoRoom)
    assert "doll was placed by an earlier step" in room.reason


def test_the_llm_is_not_offered_the_earlier_placed_object_to_move_aside():
    _, request = _after_first_clause(_toys())
    assert "doll" in dict(in_the_way(request))
    assert "doll" not in dict(in_the_way(replace(request, placed_earlier=("doll",))))


class _UndoesTheFirstStep:
    """A planner that, like a careless model, moves the first clause's doll aside again."""

    name = "careless"
    llm_calls = 0

    def __init__(self):
        self.inner = OfflinePlanner()
        self.seen: list[tuple[str, ...]] = []

    def propose(self, request):
        self.seen.append(tuple(request.placed_earlier))
        # Planned as if nothing had been placed before: the doll is taken out again.
        return self.inner.propose(replace(request, placed_earlier=()))


def test_the_pipeline_rejects_a_proposal_that_moves_an_earlier_placed_object_aside():
    planner = _UndoesTheFirstStep()
    result = _plan(_toys(), planner=planner)
    assert planner.seen[0] == () and planner.seen[1] == ("doll",)
    assert result.status == "refused"
    assert "doll must stay" in result.reason
    assert not any("doll" in {a.id for a in s.moved_aside} for s in result.steps)


def test_through_the_llm_path_the_first_steps_doll_also_stays():
    from twin.llm.ollama_llm import OllamaLLM
    from twin.reasoning.llm_planner import LLMPlanner
    from twin.testing.llm_servers import FakeOllama
    from twin.testing.prompt_oracle import PromptOracle

    with FakeOllama(reply=PromptOracle()) as srv:
        planner = LLMPlanner(OllamaLLM("oracle", host=srv.url, max_retries=0))
        result = _plan(_toys(), planner=planner)
    assert not srv.errors
    assert result.status == "refused"
    # The model was told what the first step placed, so it refused itself, no round wasted.
    assert "no proposal passed verification" not in result.reason
    assert "doll was placed on basket by an earlier step" in result.reason


def test_the_reason_names_the_kept_object_once_when_the_clause_repeats_the_support():
    # "... then put the ball there too": the clause keeps the doll's relation as well.
    result = _plan(_toys(), "put the doll in the basket, then put the ball there too")
    assert result.status == "refused"
    assert result.reason.count("doll was placed on basket by an earlier step") == 1
