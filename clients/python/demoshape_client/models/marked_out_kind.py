from enum import StrEnum

class MarkedOutKind(StrEnum):
    ANALYSIS = "analysis"
    RUN = "run"
    SWEEP = "sweep"

    def __str__(self) -> str:
        return str(self.value)
