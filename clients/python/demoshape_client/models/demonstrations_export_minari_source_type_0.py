from enum import StrEnum

class DemonstrationsExportMinariSourceType0(StrEnum):
    BOT = "bot"
    HUMAN = "human"

    def __str__(self) -> str:
        return str(self.value)
