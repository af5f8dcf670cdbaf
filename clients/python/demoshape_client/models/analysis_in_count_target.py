from enum import StrEnum

class AnalysisInCountTarget(StrEnum):
    LOG1P = "log1p"
    N = "n"

    def __str__(self) -> str:
        return str(self.value)
