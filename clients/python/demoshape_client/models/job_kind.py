from enum import StrEnum

class JobKind(StrEnum):
    ANALYSIS = "analysis"
    RUN = "run"
    SWEEP = "sweep"

    def __str__(self) -> str:
        return str(self.value)
