"""Keeps secrets out of the logs: a filter that redacts tokens in every record of the server's loggers.

Play sockets carry the session token in the query (browsers cannot set headers on a WebSocket), and uvicorn
logs every socket's path with its query at level info. The filter rewrites ``token=...`` query values and
``Bearer ...`` credentials before any handler sees them.
"""

from __future__ import annotations

import logging
import re

_SECRET = re.compile(r"(?i)(token=|bearer\s+)[^\s&\"'\]]+")
REDACTED = "[redacted]"

LOGGERS = ("uvicorn", "uvicorn.error", "uvicorn.access", "uvicorn.asgi", "demoshape")


def redact(text: str) -> str:
    return _SECRET.sub(lambda m: m.group(1) + REDACTED, text)


class RedactTokens(logging.Filter):
    def filter(self, record: logging.LogRecord) -> bool:
        try:
            message = record.getMessage()
        except Exception:  # a malformed record: leave it to the handler to report
            return True
        clean = redact(message)
        if clean != message:
            record.msg = clean
            record.args = None
        return True


_FILTER = RedactTokens()


def install() -> None:
    """Adds the filter to the server's loggers and to the root logger's handlers (idempotent)."""
    for name in LOGGERS:
        logger = logging.getLogger(name)
        if _FILTER not in logger.filters:
            logger.addFilter(_FILTER)
        for handler in logger.handlers:
            if _FILTER not in handler.filters:
                handler.addFilter(_FILTER)
    for handler in logging.getLogger().handlers:
        if _FILTER not in handler.filters:
            handler.addFilter(_FILTER)
