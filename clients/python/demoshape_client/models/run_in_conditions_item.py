from enum import StrEnum

class RunInConditionsItem(StrEnum):
    FLAT = "flat"
    INIT = "init"
    INIT_V = "init-v"
    NONE = "none"
    ORACLE_Q = "oracle-q"
    ORACLE_SHAPE = "oracle-shape"
    REWARD_ONLY = "reward-only"
    RL_VALUE = "rl-value"
    SHAPING = "shaping"

    def __str__(self) -> str:
        return str(self.value)
