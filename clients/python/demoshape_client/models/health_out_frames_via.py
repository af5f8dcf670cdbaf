from enum import StrEnum

class HealthOutFramesVia(StrEnum):
    ASGI = "asgi"
    EVENT_LOOP = "event_loop"
    NONE = "none"
    SENDER_THREAD = "sender_thread"

    def __str__(self) -> str:
        return str(self.value)
