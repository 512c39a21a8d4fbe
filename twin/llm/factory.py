"""``--llm`` specs -> backends: anthropic:MODEL, ollama:MODEL, cassette:FILE[=LIVE]."""

from __future__ import annotations

import os
from dataclasses import dataclass

from twin.errors import ConfigError, LLMError
from twin.llm.anthropic_llm import AnthropicLLM, anthropic_key_missing
from twin.llm.base import LLM
from twin.llm.cassette import CassetteLLM
from twin.llm.ollama_llm import OllamaLLM

# The backends a spec can name, and the live ones a cassette can record from.
BACKENDS = ("anthropic", "ollama", "cassette")
LIVE_BACKENDS = ("anthropic", "ollama")
VALID_FORMS = (
    "anthropic:MODEL (needs ANTHROPIC_API_KEY)",
    "ollama:MODEL (needs `ollama serve`; OLLAMA_HOST)",
    "cassette:FILE (replay recorded replies)",
    "cassette:FILE=anthropic:MODEL or cassette:FILE=ollama:MODEL (with record=True / --record: "
    "answer misses live and append them)",
    "offline (no language model: the template planner; `--llm` only)",
)


def _bad(spec: str, why: str) -> ConfigError:
    return ConfigError(f"bad LLM spec {spec!r}: {why}; valid forms: " + "; ".join(VALID_FORMS))


@dataclass(frozen=True)
class LLMSpec:
    """A parsed ``KIND:ARGUMENT`` spec."""

    # One of BACKENDS.
    kind: str
    # The model (anthropic, ollama) or ``FILE[=LIVE]`` (cassette), stripped.
    argument: str


def parse_llm_spec(spec: str) -> LLMSpec:
    """The kind and argument of an LLM spec; ConfigError (listing the valid forms) if malformed."""
    if not isinstance(spec, str) or ":" not in spec:
        raise _bad(str(spec), "expected KIND:ARGUMENT")
    kind, _, rest = spec.partition(":")
    kind = kind.strip().lower()
    if not rest.strip():
        raise _bad(spec, f"'{kind}:' needs a model or file after the colon")
    if kind not in BACKENDS:
        raise _bad(spec, f"unknown backend '{kind}'")
    return LLMSpec(kind, rest.strip())


def check_llm_spec(spec: str, *, record: bool = False, files: bool = True) -> None:
    """What a spec needs that is missing, said before anything heavy loads (a key, a file).

    ``files``: also check that a replayed cassette exists (the CLI; a program may make one
    to record into through its own code).

    Raises:
        ConfigError: the spec is malformed, or names a cassette file that does not exist
            when it is not recording a new one.
        LLMError: ANTHROPIC_API_KEY is unset for a backend that would call Anthropic.
    """
    if (spec or "offline").strip() == "offline":
        return
    parsed = parse_llm_spec(spec)
    live = spec
    if parsed.kind == "cassette":
        path, _, live = parsed.argument.partition("=")
        live = live.strip()
        records = record and bool(live)
        if files and path.strip() and not records and not os.path.exists(path.strip()):
            raise ConfigError(
                f"--llm {spec}: the cassette {path.strip()} does not exist; check the path, or "
                "record a new one with --llm cassette:FILE=anthropic:MODEL --record"
            )
        if not records:
            return
    kind, _, model = live.partition(":")
    if kind.strip().lower() == "anthropic" and not os.environ.get("ANTHROPIC_API_KEY"):
        raise LLMError(anthropic_key_missing(model.strip()))


def make_llm(spec: str, *, record: bool = False) -> LLM:
    """The backend a spec names.

    Args:
        spec: "anthropic:MODEL", "ollama:MODEL", "cassette:FILE" or "cassette:FILE=LIVE"
            where LIVE is an anthropic or ollama spec.
        record: Let a cassette's live backend answer misses (and append them). Without it
            a cassette only replays, whatever live backend it names.

    Raises:
        ConfigError: the spec is malformed, or record is asked without a live backend.
        LLMError: the backend cannot be set up (e.g. ANTHROPIC_API_KEY unset).
    """
    check_llm_spec(spec, record=record, files=False)
    parsed = parse_llm_spec(spec)
    kind, rest = parsed.kind, parsed.argument
    if kind == "anthropic":
        if record:
            raise _bad(spec, "record needs a cassette to record into")

        return AnthropicLLM(rest)
    if kind == "ollama":
        if record:
            raise _bad(spec, "record needs a cassette to record into")

        return OllamaLLM(rest)

    path, eq, live_spec = rest.partition("=")
    path, live_spec = path.strip(), live_spec.strip()
    if not path:
        raise _bad(spec, "the cassette needs a file")
    if eq and live_spec.partition(":")[0].strip().lower() not in LIVE_BACKENDS:
        raise _bad(spec, f"the live backend {live_spec!r} must be anthropic:MODEL or ollama:MODEL")
    if record and not live_spec:
        raise _bad(spec, "recording needs a live backend: cassette:FILE=anthropic:MODEL")
    live = make_llm(live_spec) if (record and live_spec) else None
    return CassetteLLM(path, live=live, live_hint=live_spec or None, name=spec)
