from enum import StrEnum

class AnalysisInLModel(StrEnum):
    LSTSQ = "lstsq"
    NNLS = "nnls"
    RIDGE = "ridge"

    def __str__(self) -> str:
        return str(self.value)
