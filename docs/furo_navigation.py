"""Furo's sidebar navigation, computed once per folder of pages instead of once per page.

Furo puts the whole table of contents in every page's sidebar: for each page it asks
Sphinx for the global toctree (``collapse=False, titles_only=True, maxdepth=-1``), which
copies the table of contents of every document, renders it, parses the HTML with
BeautifulSoup and adds its checkboxes. With 200 pages that is quadratic: half of the
build's time. Yet every page of one folder gets the same tree but for the marks of the
page itself: the ``current`` class on the branch that leads to it (its ``<li>`` and
``<ul>`` ancestors), ``current reference`` and ``href="#"`` on its own link,
``checked`` on the checkboxes of that branch and ``current-page`` on its own ``<li>``.
So this module lets Sphinx and Furo build the tree once per folder, for a document name
that is in no toctree (no marks, links relative to the folder), and adds a page's marks
by editing the few tags of its branch.

Its output is Furo's own: on the first page of each folder Furo computes the tree as
usual and the build warns (``-W`` fails it) where the two differ, as after an upgrade of
Furo, Sphinx or BeautifulSoup that changes the markup. Where a page's link is not found
exactly once the page gets Furo's own computation. Set ``AFFECTLAB_DOCS_CHECK_NAVIGATION=all``
to compare every page (as slow as without this module).

Written here rather than taken from a library: Furo has no option to reuse its tree and
no library does this; the module uses only Sphinx's public toctree function, the
``html-page-context`` event (before and after Furo's own handler) and Furo's template
variable ``furo_navigation_tree``.
"""
from __future__ import annotations

import os
import re
from dataclasses import dataclass, field

from sphinx.application import Sphinx
from sphinx.environment.adapters.toctree import global_toctree_for_doc
from sphinx.util import logging

logger = logging.getLogger(__name__)

# Furo's handler of html-page-context has the default priority (500): ours run around it.
_BEFORE_FURO, _AFTER_FURO = 400, 600
# The arguments Furo's _compute_navigation_tree gives the toctree function.
_FURO_TOCTREE = dict(collapse=False, titles_only=True, maxdepth=-1, includehidden=True)
_UNMARKED_PAGE = "_furo_navigation_unmarked_"   # a document name in no toctree
_TAG = re.compile(r"<(/?)(ul|li|a|input)\b([^>]*)>")
_CLASS = re.compile(r'\sclass="([^"]*)"')
_HREF = re.compile(r'\shref="([^"]*)"')


@dataclass
class _Tree:
    """One folder's unmarked tree: per link, the tags of the branch that leads to it."""

    html: str
    # href -> [(the <a> tag's span, its <ul>/<li> ancestors' (name, span), outermost first)]
    links: dict[str, list[tuple[tuple[int, int], list[tuple[str, tuple[int, int]]]]]] = field(
        default_factory=dict)
    # an <li>'s span -> the span of its checkbox (Furo's, for an entry with children)
    checkboxes: dict[tuple[int, int], tuple[int, int]] = field(default_factory=dict)


def _index(html: str) -> _Tree:
    """The tags of every link's branch, from the well-formed HTML Furo writes."""
    tree = _Tree(html)
    stack: list[tuple[str, tuple[int, int]]] = []
    for m in _TAG.finditer(html):
        closing, name, attrs = m.group(1), m.group(2), m.group(3)
        if name in ("ul", "li"):
            if closing:
                if not stack or stack[-1][0] != name:
                    raise ValueError(f"furo_navigation: unbalanced </{name}> at {m.start()}")
                stack.pop()
            else:
                stack.append((name, m.span()))
        elif name == "input" and "toctree-checkbox" in attrs and stack and stack[-1][0] == "li":
            tree.checkboxes.setdefault(stack[-1][1], m.span())
        elif name == "a" and not closing and (href := _HREF.search(attrs)):
            tree.links.setdefault(href.group(1), []).append((m.span(), list(stack)))
    if stack:
        raise ValueError("furo_navigation: an unclosed <ul> or <li>")
    return tree


def _add_class(tag: str, name: str, at: int | None = None) -> str:
    """The tag with a class added at position ``at`` of its class list (None: at the end)."""
    m = _CLASS.search(tag)
    if m is None:
        return f'{tag[:-1]} class="{name}">'
    classes = m.group(1).split()
    classes.insert(len(classes) if at is None else at, name)
    return tag[:m.start(1)] + " ".join(classes) + tag[m.end(1):]


def _marked(tree: _Tree, href: str) -> str | None:
    """The tree as the page whose link is ``href`` shows it, or None if that link is
    there more than once (Sphinx's marks are then not this simple)."""
    entries = tree.links.get(href, [])
    if not entries:
        return tree.html                  # a page in no toctree (search, genindex)
    if len(entries) != 1:
        return None
    (link, ancestors), html = entries[0], tree.html
    # Sphinx appends "current" to the classes of the link and of each ancestor (after an
    # <li>'s "toctree-lN", before Furo's "has-children"); Furo checks the branch's boxes
    # and appends "current-page" to the last <li> marked current, the page's own.
    edits = [(link, _HREF.sub(' href="#"', _add_class(html[link[0]:link[1]], "current", 0), 1))]
    own = [span for name, span in ancestors if name == "li"][-1:]
    for name, span in ancestors:
        tag = html[span[0]:span[1]]
        if name == "ul":
            edits.append((span, _add_class(tag, "current")))
            continue
        tag = _add_class(tag, "current", 1)
        edits.append((span, _add_class(tag, "current-page") if [span] == own else tag))
        if (box := tree.checkboxes.get(span)) is not None:
            # BeautifulSoup writes attributes sorted: "checked" comes before "class".
            edits.append((box, html[box[0]:box[1]].replace(' class="', ' checked="" class="', 1)))
    out, last = [], 0
    for (start, stop), text in sorted(edits):
        out += [html[last:start], text]
        last = stop
    out.append(html[last:])
    return "".join(out)


class FuroNavigation:
    """The html-page-context handlers that give Furo's sidebar from one tree per folder."""

    def __init__(self) -> None:
        self.trees: dict[str, _Tree] = {}
        self.checked_folders: set[str] = set()
        self.check_all = os.environ.get("AFFECTLAB_DOCS_CHECK_NAVIGATION") == "all"

    @staticmethod
    def _unmarked(folder: str) -> str:
        return f"{folder}/{_UNMARKED_PAGE}" if folder else _UNMARKED_PAGE

    def _tree(self, app: Sphinx, folder: str) -> _Tree:
        """The folder's tree as Furo makes it for a page in no toctree."""
        if folder not in self.trees:
            from furo.navigation import get_navigation_tree

            docname = self._unmarked(folder)
            assert docname not in app.env.all_docs, docname
            toctree = global_toctree_for_doc(app.env, docname, app.builder, tags=app.builder.tags,
                                             **_FURO_TOCTREE)
            html = app.builder.render_partial(toctree)["fragment"] if toctree is not None else ""
            self.trees[folder] = _index(get_navigation_tree(html))
        return self.trees[folder]

    def before_furo(self, app: Sphinx, pagename: str, templatename: str, context: dict,
                    doctree) -> None:
        """Compute the page's tree, and hide the toctree function from Furo's handler
        (which then skips its own computation) unless this page checks ours."""
        if app.builder.name != "html" or "toctree" not in context:
            return
        folder = pagename.rpartition("/")[0]
        href = app.builder.get_relative_uri(self._unmarked(folder), pagename)
        ours = _marked(self._tree(app, folder), href)
        context["_affectlab_navigation"] = ours
        if ours is None:
            return                        # Furo computes this page's tree itself
        if self.check_all or folder not in self.checked_folders:
            self.checked_folders.add(folder)
            context["_affectlab_navigation_check"] = True
            return
        context["_affectlab_toctree"] = context.pop("toctree")

    def after_furo(self, app: Sphinx, pagename: str, templatename: str, context: dict,
                   doctree) -> None:
        """Give the toctree function back, and Furo's template our tree."""
        ours = context.pop("_affectlab_navigation", None)
        if ours is None:
            return
        if context.pop("_affectlab_navigation_check", False):
            furo = context.get("furo_navigation_tree")
            if furo != ours:
                at = next((i for i, (a, b) in enumerate(zip(furo, ours)) if a != b),
                          min(len(furo), len(ours)))
                logger.warning("docs/furo_navigation.py: the sidebar of %s differs from Furo's "
                               "at character %d (Furo %r, ours %r): the cached navigation no "
                               "longer matches this Furo/Sphinx; fix it or remove it from "
                               "conf.py", pagename, at, furo[max(0, at - 40):at + 40], ours[max(0, at - 40):at + 40])
            return
        context["toctree"] = context.pop("_affectlab_toctree")
        context["furo_navigation_tree"] = ours


def setup(app: Sphinx) -> None:
    """Connect the handlers around Furo's (call from conf.py's ``setup``)."""
    navigation = FuroNavigation()
    app.connect("html-page-context", navigation.before_furo, priority=_BEFORE_FURO)
    app.connect("html-page-context", navigation.after_furo, priority=_AFTER_FURO)
