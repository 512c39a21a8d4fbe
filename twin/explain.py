"""`twin plan --explain`: every check of every step, and the rounds that were repaired."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

from twin.plan import Move
from twin.result import CheckOutcome, PlanResult


def _move(m: Move) -> str:
    x, y, yaw = m.pose.to_list()
    on = f" on {m.on}" if m.on else ""
    return f"{m.id} -> ({x:.3f}, {y:.3f}, {yaw:.0f} deg){on}"


def _move_json(m: Mapping[str, Any]) -> str:
    x, y, yaw = m["to"]
    on = f" on {m['on']}" if m.get("on") else ""
    return f"{m['id']} -> ({x:.3f}, {y:.3f}, {yaw:.0f} deg){on}"


def _check_line(ok: bool, name: str, detail: str) -> str:
    return f"      [{'pass' if ok else 'FAIL'}] {name}: {detail}"


def _checks(checks: Iterable[CheckOutcome]) -> list[str]:
    return [_check_line(c.ok, c.name, c.detail) for c in checks]


def _rejected_rounds(rounds: Iterable[Mapping[str, Any]]) -> list[str]:
    lines = []
    for r in rounds:
        moves = ", ".join(_move_json(m) for m in r["moves"]) or "nothing"
        lines.append(f"    round {r['round']} rejected: {moves}")
        lines.extend(_check_line(c["ok"], c["check"], c["detail"]) for c in r["failed"])
    return lines


def _readings(step) -> list[str]:
    """The offline reading and the planner's claimed relations, where they disagree."""
    claimed = tuple(getattr(step, "claimed", ()) or ())
    error = getattr(step, "parse_error", None)
    read = () if error else tuple(step.relations)
    if not claimed or {(r.name, r.args) for r in claimed} == {(r.name, r.args) for r in read}:
        # The reading in words, always.
        past = tuple(getattr(step, "read_past", ()) or ())
        said = f" (read past: {', '.join(past)})" if past else ""
        if getattr(step, "may_move_any", False):
            said += " (you may move whatever is in the way aside)"
        elif getattr(step, "may_move_aside", ()):
            said += f" (you may move {' and '.join(step.may_move_aside)} aside)"
        return [f"    reading: {'; '.join(map(str, read))}{said}"] if read else []
    offline = "; ".join(map(str, read)) if read else f"not understood ({error})"
    return [
        f"    offline reading: {offline}",
        f"    planner claimed: {'; '.join(map(str, claimed))}",
    ]


def _memory_lines(section) -> list[str]:
    """A restore / put-away reading: the arrangement used, its rules and unknown objects."""
    if not section:
        return []
    lines = []
    if section.get("arrangement"):
        name = f" '{section['name']}'" if section.get("name") else ""
        lines.append(
            f"  memory: arrangement {section['arrangement']}{name} of "
            f"{section.get('recorded') or 'an unknown day'} ({section.get('said', '')}); "
            f"anchor {section.get('anchor') or 'none'}, shifted by "
            f"({section['shift'][0]:+.3f}, {section['shift'][1]:+.3f}) m"
        )
    if section.get("reading"):
        lines.append(f"  reading: {section['reading']}")
    for rule in section.get("rules", ()):
        lines.append(
            f"  rule ({rule['source']}): {rule['object']} {rule['relation']} "
            f"{', '.join(rule['target'])}: {rule['because']}"
        )
    for u in section.get("unknown", ()):
        lines.append(f"  {u['said']}: it stays where it is")
    if section.get("refused"):
        lines.append(f"  refused: {section['refused']}")
    return lines


def format_checks(plan_result: PlanResult) -> str:
    """The plan's verification in words: per step, each round's checks and their outcome.

    Args:
        plan_result: A plan from ``twin.pipeline.plan_instruction``.

    Returns:
        Text for a terminal, one line per check, ending without a newline.
    """
    r = plan_result
    head = f"plan {r.status}"
    if r.method:
        head += f" ({r.method}"
        head += f", {r.llm_calls} LLM call(s)" if r.llm_calls else ""
        head += f", {r.planning_s:.2f} s)"
    lines = [head + (f": {r.reason}" if r.reason else "")]
    lines.extend(_memory_lines(r.extra.get("memory") if isinstance(r.extra, dict) else None))
    for i, step in enumerate(r.steps, 1):
        rounds = f"accepted in round {step.rounds}" + (
            f" after {len(step.repairs)} repair(s)" if step.repairs else ""
        )
        lines.append(f"  step {i}: {step.instruction!r} ({rounds})")
        if step.reference:
            lines.append(f"    reference experience: {step.reference}")
        lines.extend(_readings(step))
        lines.extend(_rejected_rounds(rj.to_json() for rj in step.repairs))
        for a in getattr(step, "moved_aside", ()):
            lines.append(f"    moved aside first: {_move(a)}: {a.why}")
        lines.append(f"    round {step.rounds} accepted: {', '.join(map(_move, step.moves))}")
        lines.extend(_checks(step.checks))
    rejected = r.extra.get("rejected")
    if rejected:
        lines.append(f"  step {rejected['step']} refused: {rejected['instruction']!r}")
        lines.extend(_rejected_rounds(rejected["rounds"]))
    return "\n".join(lines)
