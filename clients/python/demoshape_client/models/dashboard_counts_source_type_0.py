from enum import StrEnum

class DashboardCountsSourceType0(StrEnum):
    BOT = "bot"
    HUMAN = "human"

    def __str__(self) -> str:
        return str(self.value)
