"""The LLM layer: backends behind one small interface, prompts, typed replies, accounting, record/replay."""
