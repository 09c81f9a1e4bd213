"""Shared pytest setup: hypothesis runs derandomized (deterministic, no example
database) with no deadline, so the suite is reproducible and never flaky on a
loaded machine."""
from hypothesis import settings

settings.register_profile("hyperspring", derandomize=True, database=None, deadline=None, max_examples=100)
settings.load_profile("hyperspring")
