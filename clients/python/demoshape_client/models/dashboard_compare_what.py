from enum import StrEnum

class DashboardCompareWhat(StrEnum):
    RETURN = "return"
    STEPS = "steps"

    def __str__(self) -> str:
        return str(self.value)
