from enum import StrEnum

class DemonstrationsExportJsonlSourceType0(StrEnum):
    BOT = "bot"
    HUMAN = "human"

    def __str__(self) -> str:
        return str(self.value)
