from enum import StrEnum

class DemonstrationsExportNpzQualityType0(StrEnum):
    GOOD = "good"
    NONE = "none"
    OK = "ok"
    POOR = "poor"

    def __str__(self) -> str:
        return str(self.value)
