"""The one exception the bag modules raise for a user's mistake or a damaged bag."""

from __future__ import annotations


class BagError(ValueError):
    """A bag that is missing, incomplete or damaged, or a request it cannot satisfy.

    The `exoter` CLI prints it as one ``error: ...`` line (exit code 2).
    """
