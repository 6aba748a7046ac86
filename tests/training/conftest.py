"""Training tests run torch single-threaded, as the agent tests do (see tests/agents/conftest.py)."""

from tests.agents.conftest import _single_thread  # noqa: F401  (an autouse fixture)
