"""Domain errors: things a user can cause and fix. Only the CLI turns them into messages."""


class LlmastarError(Exception):
    """Base class; its message is one sentence meant for the user."""


class MapFormatError(LlmastarError):
    """A map or scenario file is missing, malformed, hostile or too large."""


class InputError(LlmastarError):
    """A command-line value (cell, planner name, option) is not acceptable."""


class LlmError(LlmastarError):
    """The LLM could not be reached or used (server down, bad model file, replay miss)."""


class LlmBudgetSpent(LlmastarError):
    """A per-plan LLM budget (calls, tokens or seconds) is used up; planners turn it into a status."""


class PluginError(LlmastarError):
    """A planner from another package failed or returned something that is not a valid Result."""
