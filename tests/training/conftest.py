"""Agent tests run torch single-threaded.

Their networks are tiny: a second intra-op thread only adds synchronisation, and when
another process shares the cores (a training run beside the tests) OpenMP's spinning
threads slow these tests down by an order of magnitude.
"""

from __future__ import annotations

from collections.abc import Iterator

import pytest
import torch


@pytest.fixture(autouse=True)
def _single_thread() -> Iterator[None]:
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)
