"""Claude through the ``anthropic`` SDK's Messages API; JSON replies via a forced tool.

A schema request sends one tool, ``answer``, whose ``input_schema`` is the schema, and
``tool_choice`` forcing it; the tool call's input is the reply (``json.dumps`` of it).
The SDK's own retries are off (``max_retries=0``): ``call_with_retries`` retries instead,
so that every backend backs off the same way and the final error reads the same.
"""

from __future__ import annotations

import json
import os
from typing import Any

from twin.errors import LLMError
from twin.llm.base import Message
from twin.llm.retry import (
    TransientLLMError,
    call_with_retries,
    is_transient_status,
    parse_retry_after,
)

TOOL_NAME = "answer"
DEFAULT_MAX_TOKENS = 2048


def wrap_schema(schema: dict[str, Any]) -> tuple[dict[str, Any], bool]:
    """A tool input schema (must be an object) for ``schema``; whether it was wrapped."""
    if schema.get("type") == "object":
        return schema, False
    return {"type": "object", "properties": {"value": schema}, "required": ["value"]}, True


def anthropic_key_missing(model: str) -> str:
    """The one line for an Anthropic backend without its key."""
    return (
        f"set ANTHROPIC_API_KEY to use anthropic:{model} (or replay a recorded cassette "
        "with --llm cassette:FILE)"
    )


class AnthropicLLM:
    """An Anthropic model (``anthropic:MODEL``).

    Args:
        model: The model name, e.g. "claude-sonnet-4-5".
        api_key: The key; default ``ANTHROPIC_API_KEY``. Never printed or logged.
        base_url: The API's address; default ``ANTHROPIC_BASE_URL``, else the SDK's.
        max_retries: Retries of a transient failure (timeout, 429, 5xx, 529).
        timeout: Seconds per HTTP request.
        retry_base_s: First backoff delay (doubles each retry).
        retry_max_s: Longest single delay.
        max_tokens: Reply length bound.
        temperature: Sampling temperature, sent only when given (this SDK's ``create`` has
            no such argument and newer models reject it, so it goes as an extra body field).
    """

    def __init__(
        self,
        model: str,
        *,
        api_key: str | None = None,
        base_url: str | None = None,
        max_retries: int = 4,
        timeout: float = 120.0,
        retry_base_s: float = 1.0,
        retry_max_s: float = 30.0,
        max_tokens: int = DEFAULT_MAX_TOKENS,
        temperature: float | None = None,
    ) -> None:
        import anthropic

        if not model:
            raise LLMError("anthropic: name a model, e.g. anthropic:claude-sonnet-4-5")
        key = api_key if api_key is not None else os.environ.get("ANTHROPIC_API_KEY")
        if not key:
            raise LLMError(anthropic_key_missing(model))
        self.name = f"anthropic:{model}"
        self.model = model
        self.calls = 0
        self.base_url = base_url or os.environ.get("ANTHROPIC_BASE_URL") or None
        self.max_retries = max_retries
        self.retry_base_s = retry_base_s
        self.retry_max_s = retry_max_s
        self.max_tokens = max_tokens
        self.temperature = temperature
        # Kept only for scrubbing messages; the client holds its own copy.
        self._secret = key
        self._client = anthropic.Anthropic(
            api_key=key, base_url=self.base_url, max_retries=0, timeout=timeout
        )

    def __repr__(self) -> str:
        return f"AnthropicLLM(model={self.model!r}, base_url={self.base_url!r})"

    def _scrub(self, text: str) -> str:
        return text.replace(self._secret, "***") if self._secret else text

    def complete(
        self,
        *,
        system: str | None,
        messages: list[Message],
        schema: dict[str, Any] | None = None,
    ) -> str:
        """The reply text; for a schema, the forced tool call's input as JSON text."""
        kwargs: dict[str, Any] = {
            "model": self.model,
            "max_tokens": self.max_tokens,
            "messages": [m.to_dict() for m in messages],
        }
        if system is not None:
            kwargs["system"] = system
        if self.temperature is not None:
            kwargs["extra_body"] = {"temperature": self.temperature}
        wrapped = False
        if schema is not None:
            input_schema, wrapped = wrap_schema(schema)
            kwargs["tools"] = [
                {
                    "name": TOOL_NAME,
                    "description": "Give your answer as this tool's input.",
                    "input_schema": input_schema,
                }
            ]
            kwargs["tool_choice"] = {"type": "tool", "name": TOOL_NAME}
        response = call_with_retries(
            lambda: self._create(kwargs),
            what=self.name,
            max_retries=self.max_retries,
            base_delay_s=self.retry_base_s,
            max_delay_s=self.retry_max_s,
        )
        self.calls += 1
        return self._reply_text(response, schema=schema, wrapped=wrapped)

    def _create(self, kwargs: dict[str, Any]):
        import anthropic

        try:
            return self._client.messages.create(**kwargs)
        except anthropic.APITimeoutError:
            raise TransientLLMError(f"{self.name}: the request timed out") from None
        except anthropic.APIConnectionError as e:
            where = self.base_url or "api.anthropic.com"
            raise TransientLLMError(
                f"{self.name}: cannot connect to {where} ({self._scrub(str(e))})"
            ) from None
        except anthropic.APIStatusError as e:
            status = e.status_code
            detail = self._scrub(_error_message(e))
            if is_transient_status(status):
                raise TransientLLMError(
                    f"{self.name}: HTTP {status} ({detail})",
                    retry_after_s=parse_retry_after(e.response.headers.get("retry-after")),
                ) from None
            if status == 401:
                raise LLMError(
                    f"{self.name}: the API rejected the key (HTTP 401: {detail}); "
                    "check ANTHROPIC_API_KEY"
                ) from None
            if status == 404:
                raise LLMError(
                    f"{self.name}: HTTP 404 ({detail}); check the model name and ANTHROPIC_BASE_URL"
                ) from None
            raise LLMError(f"{self.name}: HTTP {status} ({detail})") from None
        except anthropic.AnthropicError as e:
            raise LLMError(f"{self.name}: {type(e).__name__}: {self._scrub(str(e))}") from None

    def _reply_text(self, response: Any, *, schema: dict | None, wrapped: bool) -> str:
        blocks = list(getattr(response, "content", None) or [])
        if schema is not None:
            for block in blocks:
                if getattr(block, "type", None) == "tool_use" and block.name == TOOL_NAME:
                    value = block.input
                    if wrapped and isinstance(value, dict) and "value" in value:
                        value = value["value"]
                    return json.dumps(value, ensure_ascii=False)
        # No tool call (a refusal, a text answer): the text goes to the JSON parser, which
        # says what is wrong and asks again.
        return "".join(getattr(b, "text", "") for b in blocks if getattr(b, "type", "") == "text")


def _error_message(e: Any) -> str:
    body = getattr(e, "body", None)
    if isinstance(body, dict):
        err = body.get("error")
        if isinstance(err, dict) and err.get("message"):
            return f"{err.get('type', 'error')}: {err['message']}"
    return str(getattr(e, "message", "") or e)
