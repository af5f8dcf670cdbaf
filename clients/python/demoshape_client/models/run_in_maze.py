from enum import StrEnum

class RunInMaze(StrEnum):
    CLIFF_WALK = "cliff-walk"
    FIG3 = "fig3"
    ROOMS = "rooms"
    THREE_BANDS = "three-bands"

    def __str__(self) -> str:
        return str(self.value)
