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

    A backend the program had chosen is restored on leaving, also after an error; so is
    interactive mode. A program that had not chosen one yet keeps Agg: resolving the
    automatic choice only to restore it would open an interactive backend's connection
    to the display (Tk, Qt) in a process that only writes files.

    It also decorates a function (``@agg_backend()``), as any
    :func:`contextlib.contextmanager` does.

    Yields
    ------
    module
        ``matplotlib.pyplot``.
    """
    import matplotlib
    import matplotlib.pyplot as plt

    previous = _chosen_backend(matplotlib)
    interactive = matplotlib.is_interactive()
    switch = previous is None or previous.lower() != "agg"
    if switch:
        plt.switch_backend("agg")
        plt.ioff()
    try:
        yield plt
    finally:
        if switch and previous is not None:
            plt.switch_backend(previous)
            if interactive:
                plt.ion()


def _chosen_backend(matplotlib):
    """The backend in force, or None while matplotlib has not chosen one."""
    try:
        return matplotlib.get_backend(auto_select=False)   # matplotlib >= 3.10
    except TypeError:
        return matplotlib.rcParams._get_backend_or_none()  # older: the same query, private
