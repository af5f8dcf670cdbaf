from enum import StrEnum

class RunInCountTarget(StrEnum):
    LOG1P = "log1p"
    N = "n"

    def __str__(self) -> str:
        return str(self.value)
