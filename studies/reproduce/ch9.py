"""Chapter 9: towards perceptual validity (Etemad 2014).

Figs. 9.2, 9.3 and 9.6 and their ANOVAs come from questionnaires (the importance of the
18 elements of Table 9.1 to experienced and naive raters, and the case study's validity
ratings). They need the questionnaire study type, which is not merged yet: every figure
and number of the chapter is listed as pending until it is.
"""
from __future__ import annotations

from .registry import Chapter, Part
from .results import PartResult

PENDING = "pending: study type not merged yet (questionnaires, chapter 9)"
ITEMS = ("fig_9_2", "fig_9_3", "fig_9_6")


def run_questionnaires(ctx, folder) -> PartResult:
    from .published import load_published

    values = [v.id for v in load_published().chapter(9).values if v.cannot is None]
    return PartResult(pending={**{i: PENDING for i in values}, **{i: PENDING for i in ITEMS}})


CHAPTER = Chapter(9, (Part("questionnaires", run_questionnaires, title="Figs. 9.2, 9.3, 9.6"),))
