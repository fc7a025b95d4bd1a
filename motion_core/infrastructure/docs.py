"""Parameter texts written once, filled into docstrings (after MNE-Python's ``fill_doc``).

A parameter that many functions take (a study's data folder, a participant id, a seeded
random generator, a build's ``overwrite``) is described once in :data:`docdict`; a
docstring names the entry as ``%(key)s`` on its own line of the ``Parameters`` section,
and :func:`fill_doc` puts the text in, indented as the docstring is::

    from motion_core.infrastructure.docs import fill_doc

    @fill_doc
    def withdrawn_ids(data_dir) -> set:
        '''Ids withdrawn from the dataset.

        Parameters
        ----------
        %(data_dir)s
        '''

An entry is one or more whole numpydoc items, ``name : type`` line and text (parameters
that go together, as ``data``, ``base`` and ``source``, are one entry), so that the rendered
docs and ``help()`` read the same as a docstring typed out. A key that :data:`docdict`
does not hold fails when the module is imported, naming the function and the key; a
literal percent sign in a filled docstring is written ``%%``.

Keys are the parameter's name, with a suffix where one name means different things in
different places (``out_report``, ``out_build``). CoTW's ``segment_length``, ``slack`` and
``weights_dofs`` are not used yet: :mod:`motion_core.warping` types its texts out.
"""
from __future__ import annotations

import re

__all__ = ["docdict", "fill_doc", "KEY"]

#: a ``%(key)s`` reference in a docstring
KEY = re.compile(r"%\((\w+)\)s")

docdict: dict[str, str] = {}

# -- data folders, participants, outputs -------------------------------------------------

docdict["data_dir"] = """
data_dir : str or Path
    The study's data folder: a BIDS dataset holding ``participants.tsv``,
    ``withdrawn.tsv`` and one ``sub-<id>/ses-<n>/beh/`` folder of ratings per session
    (names and consent records are in its private folder beside it)."""

docdict["pid"] = """
pid : str
    A participant id, bare (``"P001"``) as the consent registry gives it: 1 to 32 ASCII
    letters and digits, without BIDS's ``sub-`` prefix."""

docdict["synthetic"] = """
synthetic : bool or str
    :attr:`analysis.sample.Sample.synthetic`: True when every participant is simulated,
    False when none is, a text naming the simulated ones of a mixed sample; every table,
    figure and page of the report says so."""

docdict["synthetic_ids"] = """
synthetic : bool or set of str
    Which participants are simulated: True (all), False (none) or the ids of the
    simulated ones (:func:`consent.provenance.simulated_participants`)."""

docdict["demographics"] = """
demographics : pandas.DataFrame, optional
    ``participant_id``, ``age``, ``gender`` of the data folder's ``participants.tsv``
    (:func:`analysis.sessions.read_participants`); age and gender are not reported
    without it."""

docdict["simulated_map"] = """
simulated : dict, optional
    Participant id -> whether simulated (:attr:`analysis.datafolder.DataFolder.synthetic_participants`):
    adds the ``simulated`` column (1/0); left out when None."""

docdict["source_data_dir"] = """
source : str or Path
    The study's data folder (a BIDS dataset of session files), read once."""

docdict["data_datafolder"] = """
data : analysis.datafolder.DataFolder
    The study's data folder, each of its files read once and withdrawn participants'
    sessions refused (:meth:`analysis.datafolder.DataFolder.of`)."""

docdict["overwrite_report"] = """
overwrite : bool, default False
    Write the report into a folder that holds other things
    (:func:`analysis.htmlreport.report_folder`); without it such a folder is refused."""

docdict["task_practice"] = """
task : str, optional
    Only the session files of this BIDS task (``*_task-<task>_beh.tsv``); all by default.
practice : bool, default False
    Keep the practice trials (left out by default).
timed_out : bool, default False
    Keep the timed-out trials (``timed_out`` true: no answer by the deadline, response
    n/a; left out by default, the display timing counts them)."""

docdict["data_dir_or_folder"] = """
data_dir : str or Path or analysis.datafolder.DataFolder
    The study's data folder (a BIDS dataset of session files), or the
    :class:`~analysis.datafolder.DataFolder` that has read it."""

docdict["withdrawn_count"] = """
withdrawn : int, default 0
    How many participants withdrew, for the sample's description."""

docdict["free_text_report"] = """
free_text : bool, default False
    Show the typed answers in the report (``typed_answers.csv``); left out by default,
    since typed text may name people."""

# -- a study type's members (studies.study_types.StudyType) -----------------------------

docdict["study_config"] = """
study : pydantic.BaseModel
    The study configuration, read and validated by the type's ``load``."""

docdict["report_build"] = """
report : dict
    The build report the type's ``build`` returned (counts of what it wrote)."""

docdict["out_built"] = """
out : str or Path
    The folder the study was built into."""

docdict["study_yaml_simulate"] = """
study_yaml : str or Path
    The ``study.yaml`` of a built study folder (one this type's builder wrote).
n : int
    How many simulated participants to write, at least 1.
data_dir : str or Path
    The BIDS data folder the sessions are written into, created if new, the next free
    ids taken in one that has participants; a folder holding a real session is refused.
seed : int, default 0
    Seed of every random choice: the same seed writes the same answers.
progress : bool, default False
    Show a progress bar on standard error."""

docdict["data_action"] = """
data : analysis.datafolder.DataFolder or str or Path
    The study's data folder as the driver checked and read it once, or the path of a
    CSV for a type with a ``--csv`` option."""

docdict["result_summary"] = """
result : analysis.results.AnalysisResult
    What the type's ``analyze`` returned.
out : str or Path
    The report folder it wrote."""

docdict["actions_type"] = """
actions : argparse._SubParsersAction
    The actions of ``affectlab NAME``; each parser added sets its ``run``."""

docdict["options_action"] = """
**options : dict
    The values of the type's extra options of this action (:attr:`StudyType.options`),
    by argparse ``dest``."""

docdict["kind_build"] = """
kind : str, optional
    The study type building (one of :data:`studies.building.BUILDERS`, or a registered
    type): an earlier build of another type is refused, and what its builds do not write
    is kept by a rebuild. None accepts any earlier build."""

docdict["display_build"] = """
display : studies.building.BuildDisplay
    The study's ``display`` settings: window size, point-light or stick-figure mode, dot
    radius, line width, camera angles, stimulus size and monitor profile."""

# -- simulated participants (studies/*/simulate.py) -------------------------------------

docdict["study_path_simulate"] = """
study_path : str or Path
    The built study's ``study.yaml``.
n_participants : int
    How many simulated participants, at least 1.
data_dir : str or Path
    The BIDS data folder written into (created if new, the next free ids taken); one
    that holds a real session is refused before anything is written."""

docdict["seed_progress_simulate"] = """
seed : int, default 0
    Seed of the participants' ages, genders and answers: the same seed writes the same
    sessions.
progress : bool, default False
    Show a progress bar on standard error."""

docdict["study_path_autopilot"] = """
study_path : str or Path
    The study YAML the real session runs.
pid : str
    The participant's id (with ``seed``, their random stream).
session : int, default 1
    The session number.
seed : int, default 0
    The simulation's seed, as for the simulated sessions."""

docdict["timing"] = """
timing : pandas.DataFrame, optional
    The sessions' display timing (:attr:`analysis.datafolder.DataFolder.display_timing`), shown in
    a section of its own; none by default (simulated sessions have none)."""

docdict["out_report"] = """
out : str or Path
    The report folder: new, empty, or an earlier report of the same command (which is
    replaced); anything else is refused."""

docdict["out_build"] = """
out : str or Path
    The build's folder: new, empty, or an earlier build of the same study type (replaced
    only with ``overwrite``, and never while its ``data`` folder holds recorded
    sessions); anything else is refused, nothing changed."""

docdict["overwrite_build"] = """
overwrite : bool, default False
    Rebuild over an earlier build in ``out``; without it the folder is refused, since
    sessions recorded against its stimuli must not see them change."""

docdict["progress"] = """
progress : bool, default True
    Show a progress bar on standard error (``tqdm``); nothing of the output depends on it."""

docdict["path_yaml"] = """
path : str or Path
    The YAML file; relative paths in it are read from its folder. Every error names the
    file, the line and the key."""

docdict["data_base_source"] = """
data : dict or None
    The parsed YAML mapping (``None``, an empty file, is validated as ``{}``).
base : str or Path, default "."
    The folder relative paths in it are read from.
source : str or Path, optional
    What error messages call the mapping (the file it came from)."""

# -- output folders (motion_core.infrastructure.outputs) ----------------------------------

docdict["expert"] = """
expert : str
    An expert's pseudonymous id in the feature editor: 1 to 32 ASCII letters and digits
    (no names)."""

docdict["step_editor"] = """
step : str
    A step of the editor's session: ``"practice"`` or a theme (``"happy"``, ``"sad"``,
    ``"energetic"``, ``"tired"``, ``"feminine"``, ``"masculine"``)."""

docdict["what_output"] = """
what : str
    What the command writes (``"report"``, ``"build"``, ``"demo"``): the lines on the
    terminal and the error lines name it."""

docdict["flag"] = """
flag : str, default "-o"
    The command-line option that named the folder, for the error lines."""

docdict["error_type"] = """
error : type, default ParameterError
    The exception raised (a subclass of :class:`~motion_core.errors.AffectlabError`)."""

docdict["carry"] = """
carry : callable, optional
    ``carry(name) -> bool``: whether an entry (by its name) of the earlier output is kept
    across the replacement: what the command did not write (the user's notes, data,
    reports). None keeps nothing."""

docdict["marker_command"] = """
command : str
    The command whose output the marker records (``"demo"``)."""

# -- motion, randomness -------------------------------------------------------------------

docdict["jmap"] = """
jmap : JointMap, optional
    The skeleton's semantic joints (:class:`~motion_core.families.JointMap`); detected
    from the joint names when omitted."""

docdict["rng"] = """
rng : numpy.random.Generator
    The source of every random choice made here (``numpy.random.default_rng(seed)``);
    the same seeded generator gives the same result."""

docdict["seed"] = """
seed : int
    Seed of every random choice (``numpy.random.default_rng``): the same seed gives the
    same result."""

docdict["theme"] = """
theme : str
    An affect or style theme of the thesis's studies: ``"happy"``, ``"sad"``,
    ``"energetic"``, ``"tired"``, ``"feminine"`` or ``"masculine"``."""

# -- the reproduction of the thesis (studies.reproduce) ---------------------------------

docdict["cls_motion"] = """
cls : str
    A class of walks: ``"neutral"``, ``"happy"``, ``"sad"``, ``"tired"``, ``"energetic"``,
    ``"feminine"``, ``"masculine"`` (and, in the Bandai data, ``"old"``, ``"young"``)."""

docdict["dataset_bandai"] = """
dataset : {"dataset-1", "dataset-2"}, default "dataset-1"
    The Bandai data set (ignored for the walker)."""

docdict["ctx_reproduce"] = """
ctx : studies.reproduce.registry.RunContext
    The run's settings (output folder, quick, data, seed)."""

docdict["ch_part"] = """
ch : studies.reproduce.registry.Chapter
    The chapter.
part : studies.reproduce.registry.Part
    One of its parts."""

docdict["ctx_folder_part"] = """
ctx : studies.reproduce.registry.RunContext
    The run's settings (output folder, quick, data, seed) and its motion source.
folder : Path
    The part's output folder (``OUT/ch<N>/<part>``): its figures and tables go there."""

docdict["published"] = """
published : studies.reproduce.published.Published
    The thesis's published values (:func:`studies.reproduce.published.load_published`)."""

docdict["noise_person_sd"] = """
noise : float
    The SD of one rating's noise, scale points.
person_sd : float
    The SD of a respondent's own offset (the same on every item), scale points."""

# -- CoTW (chapter 4) --------------------------------------------------------------------

docdict["segment_length"] = """
segment_length : int
    ``lambda`` of CoTW (thesis section 4.3): frames per segment of the length-matched
    input, ``4 <= lambda <= m // 2``."""

docdict["slack"] = """
slack : int
    ``delta`` of CoTW (thesis section 4.3): how far each segment may stretch or shrink,
    frames, ``0 <= delta <= lambda - 4``."""

docdict["weights_dofs"] = """
weights : array_like, shape (n_dofs,), optional
    DOF weights ``u_i >= 0`` (thesis Eq. 4.5); all ones by default."""

# -- the analyses' tables and figures ----------------------------------------------------

docdict["norm_additivity"] = """
norm : pandas.DataFrame
    The additivity study's normalised ratings (:func:`analysis.additivity.model.normalise`):
    ``participant_id``, ``class``, ``condition``, ``rating``, ``normalized`` (Eq. 5.1,
    0 to 1; NaN for a participant who rated everything of a class alike), ``n_limbs``."""

docdict["val_additivity"] = """
val : pandas.DataFrame
    The additivity study's validation answers (:attr:`analysis.additivity.model.AdditivityData.validation`):
    ``participant_id``, ``sequence`` (the class of the average walk shown), ``perceived``
    (the class named)."""

docdict["fit_capped_additivity"] = """
fit : analysis.additivity.model.AdditivityFit
    The additivity model with calculated ratings as sums (not capped).
capped : analysis.additivity.model.AdditivityFit
    The same with calculated ratings capped at 1."""

docdict["folder_figure"] = """
folder : str or Path
    The report folder; the figure is written there as PNG and SVG
    (:func:`analysis.plotting.save_figure`), and its PNG's file name returned."""

docdict["pred_recognition"] = """
pred : pandas.DataFrame
    One row per test prediction of the recognition evaluation
    (:func:`analysis.recognition.evaluation.predictions_frame`): ``protocol``,
    ``problem`` (a theme, or ``"multiclass"``), ``classifier``, ``parameter``, ``true``,
    ``predicted``, ``correct``."""

docdict["acc_recognition"] = """
acc : pandas.DataFrame
    Recognition accuracies (:func:`analysis.recognition.evaluation.accuracy`):
    ``protocol``, ``problem``, ``classifier``, ``parameter``, ``accuracy`` (percent),
    ``n`` (test cycles)."""

docdict["themes_recognition"] = """
themes : sequence of str
    The themes of the binary (theme against neutral) problems, in the table's order."""

docdict["kinds_perception"] = """
kinds : pandas.DataFrame
    The choice trials with their kinds of answer
    (:func:`analysis.recognition.perception.answer_kinds`)."""

docdict["cycle_set"] = """
cycle_set : motion_core.recognition.CycleSet
    The labelled gait cycles (clips, their classes, the neutral class)."""

docdict["folder_questionnaire_figure"] = """
folder : str or Path
    The report folder; the figure is written there as PNG and SVG, and its PNG's file
    name returned.
name : str
    The figure files' stem (``"items_<block>"``).
title : str
    The figure's title.
scale : dict, optional
    The items' rating scale (``min``, ``max`` and the labelled ends ``low``, ``high``):
    sets the axis and its label; the data's range by default."""

docdict["df_sessions"] = """
df : pandas.DataFrame
    The session rows (:func:`analysis.sessions.load_sessions`): ``participant_id``,
    ``block``, ``class``, ``condition``, ``question_type``, ``response``, ..."""

docdict["ratings_style"] = """
ratings : pandas.DataFrame
    The synthesis ratings (:func:`analysis.style.tables.synthesis_ratings`):
    ``participant_id``, ``theme``, ``k``, ``w``, ``rating``."""

docdict["data_questionnaire"] = """
data : analysis.questionnaire.answers.QuestionnaireData
    The questionnaire answers, one row per answer, and the items' descriptions
    (:func:`analysis.questionnaire.answers.from_sessions`)."""

docdict["block_questionnaire"] = """
block : str
    A block of the questionnaire (its name in the study definition and the ``block``
    column of the answers)."""

docdict["scores_component"] = """
scores : pandas.DataFrame
    Each participant's component scores: ``participant_id``, ``group``, ``item_group``,
    ``score`` (:func:`analysis.questionnaire.answers.component_scores`)."""


def _indent_count(lines) -> int:
    """The smallest indentation of the non-blank lines (0 when there are none)."""
    counts = [len(line) - len(line.lstrip()) for line in lines if line.strip()]
    return min(counts, default=0)


_indented: dict[int, dict] = {}


def _entries(indent: int) -> dict:
    """:data:`docdict` with every line after an entry's first indented by ``indent``
    spaces (the first takes the indentation of the ``%(key)s`` it replaces)."""
    if indent not in _indented:
        pad = " " * indent
        _indented[indent] = {key: "\n".join(line if k == 0 else pad + line
                                            for k, line in enumerate(text.strip("\n").splitlines()))
                             for key, text in docdict.items()}
    return _indented[indent]


def fill_doc(obj):
    """Fill the ``%(key)s`` of a docstring with the texts of :data:`docdict` (a decorator).

    A class is filled too, and so is every function, static or class method and property
    defined in its body whose docstring holds a key.

    Parameters
    ----------
    obj : callable or type
        The function, method or class whose ``__doc__`` is filled in place.

    Returns
    -------
    callable or type
        ``obj`` itself.

    Raises
    ------
    KeyError
        If a docstring names a key that :data:`docdict` does not define (at import, naming
        the function and the key), or holds a lone ``%`` (write ``%%``).
    """
    _fill(obj)
    if isinstance(obj, type):
        for name, member in vars(obj).items():
            target = member.__func__ if isinstance(member, (staticmethod, classmethod)) else \
                member.fget if isinstance(member, property) else member
            if callable(target) and KEY.search(getattr(target, "__doc__", None) or ""):
                _fill(target)
    return obj


def _fill(obj) -> None:
    docstring = obj.__doc__
    if not docstring:
        return
    lines = docstring.splitlines()
    entries = _entries(_indent_count(lines[1:]) if len(lines) > 1 else 0)
    where = f"{getattr(obj, '__module__', '?')}.{getattr(obj, '__qualname__', repr(obj))}"
    missing = sorted(set(KEY.findall(docstring)) - set(entries))
    if missing:
        raise KeyError(f"fill_doc: the docstring of {where} names {', '.join('%(' + k + ')s' for k in missing)}, "
                       f"which motion_core.infrastructure.docs.docdict does not define; add the text there "
                       f"or fix the key (defined: {', '.join(sorted(docdict))})")
    try:
        obj.__doc__ = docstring % entries
    except (TypeError, ValueError) as exc:
        raise KeyError(f"fill_doc: the docstring of {where} cannot be filled ({exc}); a literal percent sign "
                       f"in a filled docstring is written %%") from None
