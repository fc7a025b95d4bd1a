"""Docstrings: every public function of the covered modules documents each of its parameters
(numpydoc ``Parameters``), and the shared parameter texts (:mod:`motion_core.infrastructure.docs`)
are filled in, with an unknown key refused when its module is imported.
"""
from __future__ import annotations

import ast
import importlib
import importlib.util
import inspect
import sys
import textwrap
from pathlib import Path

import pytest

from motion_core.infrastructure.docs import KEY, docdict, fill_doc

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("motion_core", "stimuli", "studies", "consent", "analysis")

#: the packages whose public functions must all document every parameter ...
COVERED = ("motion_core", "stimuli", "consent", "analysis", "studies")
#: ... but for these modules (or packages), being rewritten by other work: remove a name
#: once its functions document their parameters. Empty: every module is covered.
NOT_YET = ()


def _metrics():
    spec = importlib.util.spec_from_file_location("code_metrics", ROOT / "scripts" / "code_metrics.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _within(module: str, names) -> bool:
    return any(module == n or module.startswith(n + ".") for n in names)


def test_every_public_function_of_the_covered_modules_names_each_parameter():
    metrics = _metrics()
    mods = {m: p for m, p in metrics.modules(ROOT).items() if _within(m, COVERED) and not _within(m, NOT_YET)}
    assert len(mods) > 100          # the packages were found, not an empty walk
    checked = list(metrics.public_api(mods))
    assert len(checked) > 450
    missing = [f"{m}.{f}: {', '.join(names)}" for m, f, names in metrics.undocumented(ROOT, mods)]
    assert not missing, "public functions whose Parameters section leaves parameters out:\n" + "\n".join(missing)


def test_the_parameter_check_reads_numpydoc_sections_and_shared_texts():
    metrics = _metrics()
    doc = textwrap.dedent("""\
        Summary.

        Parameters
        ----------
        a, b : int
            Two numbers.
        *args : tuple
        %(pid)s

        Returns
        -------
        c : int
        """)
    assert metrics.documented_parameters(doc, docdict) == {"a", "b", "args", "pid"}
    # a name only in Returns, or only in the text, is not documented
    assert "c" not in metrics.documented_parameters(doc, docdict)
    assert metrics.documented_parameters("Summary mentioning a and b.", docdict) == set()


def _docstrings(tree):
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            doc = ast.get_docstring(node, clean=False)
            if doc:
                yield getattr(node, "name", "<module>"), doc


def _sources():
    for package in PACKAGES:
        yield from sorted((ROOT / package).rglob("*.py"))


def test_every_key_a_docstring_names_is_defined():
    used = {}
    for path in _sources():
        if path == ROOT / "motion_core" / "infrastructure" / "docs.py":
            continue            # its own docstring shows the syntax
        for name, doc in _docstrings(ast.parse(path.read_text(encoding="utf-8"))):
            for key in KEY.findall(doc):
                used.setdefault(key, f"{path.relative_to(ROOT)}: {name}")
    assert used, "no docstring uses the shared texts"
    unknown = {k: where for k, where in used.items() if k not in docdict}
    assert not unknown, f"keys not in docdict: {unknown}"


def test_every_shared_text_is_numpydoc_items_named_as_its_key():
    for key, text in docdict.items():
        lines = text.strip("\n").splitlines()
        items = [line for line in lines if not line.startswith(" ")]
        names = [n for item in items for n in item.split(" : ")[0].lstrip("*").split("_")]
        assert all(" : " in item for item in items) and lines[0] in items, key
        # the key is the parameter's name, with what tells it apart (out_report), or the items' names
        assert items[0].split(" : ")[0].lstrip("*") in key or set(key.split("_")) & set(names), key
        assert all(line.strip() for line in lines) and not lines[-1] in items, key      # each item described
        assert "%" not in text, key


def _filled_modules():
    for path in _sources():
        if "fill_doc" in path.read_text(encoding="utf-8") and path.name != "docs.py":
            rel = path.relative_to(ROOT).with_suffix("")
            yield ".".join(rel.parts[:-1] if rel.name == "__init__" else rel.parts)


def _documented(module):
    for _, obj in inspect.getmembers(module):
        if getattr(obj, "__module__", None) != module.__name__:
            continue
        yield obj
        if isinstance(obj, type):
            for member in vars(obj).values():
                target = getattr(member, "__func__", None) or getattr(member, "fget", None) or member
                if callable(target):
                    yield target


def test_no_filled_docstring_keeps_a_key_and_each_reads_as_numpydoc():
    numpydoc = pytest.importorskip("numpydoc.docscrape")
    names = list(_filled_modules())
    assert names, "no module uses fill_doc"
    filled = 0
    for name in names:
        module = importlib.import_module(name)
        assert not KEY.search(module.__doc__ or ""), name
        for obj in _documented(module):
            doc = getattr(obj, "__doc__", None) or ""
            assert "%(" not in doc, f"{name}.{getattr(obj, '__qualname__', obj)} keeps a key"
            parsed = numpydoc.NumpyDocString(inspect.cleandoc(doc)) if "Parameters\n" in doc else None
            if parsed is not None and any(docdict[k].split(" : ")[0].strip() in
                                          {p.name for p in parsed["Parameters"]} for k in ("pid", "data_dir")):
                filled += 1
                for param in parsed["Parameters"]:
                    assert param.desc or param.type, (name, obj, param.name)
    assert filled >= 5      # the shared texts are in use, and each parses as one parameter with its text


def test_a_filled_text_takes_the_docstring_indentation():
    def withdrawn(data_dir, pid):
        """Summary.

        Parameters
        ----------
        %(data_dir)s
        %(pid)s
        """

    doc = inspect.cleandoc(fill_doc(withdrawn).__doc__)
    numpydoc = pytest.importorskip("numpydoc.docscrape")
    params = numpydoc.NumpyDocString(doc)["Parameters"]
    assert [p.name for p in params] == ["data_dir", "pid"]
    assert params[1].type == "str" and " ".join(params[1].desc).startswith("A participant id")
    assert "withdrawn.tsv" in " ".join(params[0].desc)


def test_an_unknown_key_fails_at_import_naming_the_function_and_the_key(tmp_path, monkeypatch):
    (tmp_path / "badly_documented.py").write_text(textwrap.dedent('''\
        from motion_core.infrastructure.docs import fill_doc


        @fill_doc
        def count(data_dir):
            """Count.

            Parameters
            ----------
            %(data_folder)s
            """
        '''), encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.raises(KeyError) as caught:
        importlib.import_module("badly_documented")
    text = str(caught.value)
    assert "badly_documented.count" in text and "%(data_folder)s" in text and "docdict" in text
    sys.modules.pop("badly_documented", None)


def test_a_lone_percent_sign_is_refused_and_a_doubled_one_kept():
    def half(x):
        """Half of ``x`` (50 % of it).

        Parameters
        ----------
        x : float
        """

    with pytest.raises(KeyError, match="percent sign"):
        fill_doc(half)

    def doubled(x):
        """Half of ``x`` (50 %% of it), a participant ``%(pid)s``."""

    assert "50 % of it" in fill_doc(doubled).__doc__


def test_a_class_is_filled_with_its_methods():
    @fill_doc
    class Registry:
        """Participants.

        Parameters
        ----------
        %(data_dir)s
        """

        def withdraw(self, pid):
            """Withdraw.

            Parameters
            ----------
            %(pid)s
            """

        @classmethod
        def open(cls, data_dir):
            """Open.

            Parameters
            ----------
            %(data_dir)s
            """

    for doc in (Registry.__doc__, Registry.withdraw.__doc__, Registry.open.__doc__):
        assert "%(" not in doc and " : " in doc
