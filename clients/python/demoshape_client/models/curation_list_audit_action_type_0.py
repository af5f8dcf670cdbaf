from enum import StrEnum

class CurationListAuditActionType0(StrEnum):
    LABEL = "label"
    WITHDRAWAL = "withdrawal"

    def __str__(self) -> str:
        return str(self.value)
