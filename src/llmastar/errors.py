"""Domain errors: things a user can cause and fix. Only the CLI turns them into messages."""


class LlmastarError(Exception):
    """Base class; its message is one sentence meant for the user."""


class MapFormatError(LlmastarError):
    """A map or scenario file is missing, malformed, hostile or too large."""


class InputError(LlmastarError):
    """A command-line value (cell, planner name, option) is not acceptable."""
