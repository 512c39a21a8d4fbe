"""The language benchmark's parts as a regression test (benchmarks/language.py): no part is
ever read wrongly, no must-refuse instruction is read, and none reads fewer correctly than
it did when last measured. `blind` is the set written by an author who never read the
code (issue 22), `blind2` a second such set (63 tasks, 4 tables)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
# Read correctly when last measured (placements); a change that reads fewer fails.
FLOORS = {"dev": 160, "test": 142, "fresh": 44, "blind": 78, "blind2": 47}


@pytest.fixture(scope="module")
def language():
    spec = importlib.util.spec_from_file_location(
        "language_bench", ROOT / "benchmarks" / "language.py"
    )
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("part", sorted(FLOORS))
def test_a_part_is_never_read_wrongly(language, part):
    r = language.run_part(part)
    bad = [f"{row['id']}: {row['detail']}" for row in r["rows"] if row["outcome"] == "wrong"]
    assert not bad, bad
    assert r["must_refuse_read"] == 0
    assert r["read_correctly"] >= FLOORS[part], [
        f"{row['id']}: {row['detail']}" for row in r["rows"] if row["outcome"] == "refused"
    ]
