from enum import StrEnum

class LabelOutTarget(StrEnum):
    EPISODE = "episode"
    GAME = "game"

    def __str__(self) -> str:
        return str(self.value)
