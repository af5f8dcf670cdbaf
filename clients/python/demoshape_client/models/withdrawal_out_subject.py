from enum import StrEnum

class WithdrawalOutSubject(StrEnum):
    PLAYER = "player"
    PLAYER_ID = "player_id"
    SESSION_ID = "session_id"

    def __str__(self) -> str:
        return str(self.value)
