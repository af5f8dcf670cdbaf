from enum import StrEnum

class DemonstrationSummarySource(StrEnum):
    BOT = "bot"
    HUMAN = "human"

    def __str__(self) -> str:
        return str(self.value)
