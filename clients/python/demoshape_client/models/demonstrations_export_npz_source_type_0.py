from enum import StrEnum

class DemonstrationsExportNpzSourceType0(StrEnum):
    BOT = "bot"
    HUMAN = "human"

    def __str__(self) -> str:
        return str(self.value)
