from enum import StrEnum

class LabelInQualityType0(StrEnum):
    GOOD = "good"
    OK = "ok"
    POOR = "poor"

    def __str__(self) -> str:
        return str(self.value)
