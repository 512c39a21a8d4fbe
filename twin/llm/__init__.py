"""Language-model backends behind one interface (see base.LLM).

- ``factory.make_llm(spec)``: "anthropic:MODEL", "ollama:MODEL", "cassette:FILE[=LIVE]".
- ``anthropic_llm.AnthropicLLM``, ``ollama_llm.OllamaLLM``: live backends (bounded retries
  with backoff in ``retry``).
- ``cassette.CassetteLLM``: the SPEC cassette (replay, record, pending misses).
- ``structured.complete_json``: strict JSON replies, validated, asked again on error.

Backends import their SDKs only when constructed, so importing this package is cheap.
"""
