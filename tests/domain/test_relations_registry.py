"""The one relation table (twin.relations.RELATIONS): everything reads a relation there."""

from __future__ import annotations

import dataclasses

import pytest

from tests.support import obj, offline_plan
from twin import relations
from twin.reasoning.language import fallback, phrases
from twin.reasoning.prompts import RELATION_NAMES
from twin.relations import RELATIONS, Relation, gap
from twin.scene import Scene, Workspace


def test_every_relation_has_phrases_and_the_fallback_knows_them_all():
    assert all(phrases.phrases_of(name) for name in RELATIONS)
    # The embedding fallback's options once left out "together".
    assert {kind for kind, _ in fallback._relation_options()} == set(RELATIONS)
    assert RELATION_NAMES == tuple(RELATIONS)


def test_arity_and_words_come_from_the_table(monkeypatch):
    with pytest.raises(ValueError, match="takes 3"):
        Relation("between", ("a", "b"))
    assert str(Relation("left_of", ("cup", "plate"))) == "cup to the left of plate"
    monkeypatch.setitem(
        RELATIONS, "left_of", dataclasses.replace(RELATIONS["left_of"], words="west of")
    )
    assert str(Relation("left_of", ("cup", "plate"))) == "cup west of plate"


def _scene():
    return Scene(
        "t",
        Workspace(0.70, 0.50),
        (obj("cup", "box", (0.05, 0.05, 0.08), 0.2, 0.1), obj("plate", "box", (0.1, 0.1, 0.02))),
    )


@pytest.mark.parametrize("canonical", [0.04, 0.07])
def test_the_offline_planner_places_at_the_tables_canonical_gap(monkeypatch, canonical):
    kind = dataclasses.replace(RELATIONS["left_of"], canonical_gap=canonical)
    monkeypatch.setitem(relations.RELATIONS, "left_of", kind)
    result = offline_plan(_scene(), "put the cup to the left of the plate")
    assert result.status == "ok", result
    after = result.steps[-1].state
    assert gap(after.get("cup"), after.get("plate")) == pytest.approx(canonical, abs=0.006)
