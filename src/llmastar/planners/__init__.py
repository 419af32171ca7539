"""Planners that consult an advisor (an LLM, the oracle bound, or a person) around a correct search."""
