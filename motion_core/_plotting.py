"""Plotting without touching the caller's matplotlib backend.

Library code that writes figures to files must not switch the global backend for the
program that imported it (a researcher's notebook or an interactive session keeps its
own). :func:`agg_backend` selects the non-interactive Agg backend for the duration of a
``with`` block and restores the previous one afterwards, as MNE's report does.
"""
from __future__ import annotations

from contextlib import contextmanager


@contextmanager
def agg_backend():
    """Use matplotlib's Agg backend inside the block; give back ``pyplot``.

    The backend in force before (resolved first if matplotlib had not chosen one yet)
    is restored on leaving, also after an error; so is interactive mode.

    Yields
    ------
    module
        ``matplotlib.pyplot``.

    It also decorates a function (``@agg_backend()``), as any
    :func:`contextlib.contextmanager` does.
    """
    import matplotlib
    import matplotlib.pyplot as plt

    previous = matplotlib.get_backend()
    interactive = matplotlib.is_interactive()
    switch = previous.lower() != "agg"
    if switch:
        plt.switch_backend("agg")
        plt.ioff()
    try:
        yield plt
    finally:
        if switch:
            plt.switch_backend(previous)
            if interactive:
                plt.ion()
