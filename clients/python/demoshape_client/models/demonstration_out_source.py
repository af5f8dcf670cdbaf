from enum import StrEnum

class DemonstrationOutSource(StrEnum):
    BOT = "bot"
    HUMAN = "human"

    def __str__(self) -> str:
        return str(self.value)
