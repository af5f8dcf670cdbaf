from enum import StrEnum

class DashboardRunValuesWhich(StrEnum):
    INITIAL_VALUE = "initial_value"
    STATE_VALUE = "state_value"

    def __str__(self) -> str:
        return str(self.value)
