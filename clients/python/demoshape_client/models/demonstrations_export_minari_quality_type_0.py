from enum import StrEnum

class DemonstrationsExportMinariQualityType0(StrEnum):
    GOOD = "good"
    NONE = "none"
    OK = "ok"
    POOR = "poor"

    def __str__(self) -> str:
        return str(self.value)
