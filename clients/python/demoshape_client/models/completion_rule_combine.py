from enum import StrEnum

class CompletionRuleCombine(StrEnum):
    ALL = "all"
    ANY = "any"

    def __str__(self) -> str:
        return str(self.value)
