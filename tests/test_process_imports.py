"""Nothing the test session imports brings ``sphinx`` into the pytest process.

pyglet, on its first import, takes ``sphinx`` in ``sys.modules`` for a build of its own
documentation (``pyglet/__init__.py``) and swaps its display classes for abstract ones:
every PsychoPy window opened in the process afterwards fails or segfaults. The docs tests
run Sphinx in a subprocess; this test fails if a module imports it in-process again.
"""
import sys


def test_collecting_the_tests_does_not_import_sphinx_into_the_process():
    assert "sphinx" not in sys.modules, "a test module imported sphinx in-process (see tests/test_docs.py)"
    assert not getattr(sys, "is_pyglet_doc_run", False)
