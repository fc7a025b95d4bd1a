"""Style features and their studies (Etemad 2014, chapters 6-7) as a study type:
``affectlab style extract|translate|synthesise`` (features of one clip, onto another, a
theme's RBF features added) and ``affectlab style build|run|simulate|analyze|export`` (a
synthesis or translation study)."""
from __future__ import annotations

from studies.study_types import NamedStudyType
from motion_core.infrastructure.docs import fill_doc


class StyleStudyType(NamedStudyType):
    """A synthesis or translation study of style features; its own actions work on clips."""

    name = "style"
    help = "extract, translate and synthesise style features"
    example = "studies/style/examples/synthesis.yaml"
    build_help = "build a style study (synthesis or translation) from its YAML"
    run_help = "a real PsychoPy session on a built style study"
    analyze_help = "ANOVA (Table 7.5), Figs. 7.12/7.14, recognition matrices, report"
    participants = 16
    schemas = {"style-synthesis": "the style synthesis study (chapter 7)",
               "style-translation": "the style translation study (chapter 6)"}

    config_model = ".config:StyleStudy"
    schema_models = {"style-synthesis": ".config:SynthesisStudy", "style-translation": ".config:TranslationStudy"}
    loader = ".config:load_style_study"
    builder = ".build:build_style_study"
    simulator = ".simulate:simulate_style_sessions"
    observer_answers, observer_model = ".simulate:style_answers", ".simulate:StyleObserver"
    compute = "analysis.style.report:compute_style"
    exporter = "analysis.export:style_export"
    extra_actions = ".study_type:add_feature_actions"    # extract, translate, synthesise
    built = ("built {stimuli} stimuli ({design}) in {out} (study.yaml, manifest.json, build_report.md, "
             "contact_sheet.png)")

    @fill_doc
    def analysis_summary(self, result, out):
        """The lines ``analyze`` prints.

        Parameters
        ----------
        %(result_summary)s
        """
        return "\n".join([f"analysed {result.sample.n_included} participants ({', '.join(result.blocks)}); report: "
                          f"{out}/report.html"] + [f"warning: {note}" for note in result.notes])


@fill_doc
def add_feature_actions(actions):
    """The actions on clips: ``extract``, ``translate``, ``synthesise``.

    Parameters
    ----------
    %(actions_type)s
    """
    from studies.cli.actions import add_action

    e = add_action(actions, "extract", "movement, posture and time parts of a stylistic clip", run_extract)
    e.add_argument("stylistic", help="the stylistic clip (.bvh/.amc)")
    e.add_argument("neutral", nargs="+", help="candidate neutral clips of the same skeleton")
    e.add_argument("-o", "--output", required=True, help="FEATURES.json to write")
    e.add_argument("--cycle", default="auto", choices=("auto", "whole"),
                   help="auto: treadmill each walk and use its middle accepted gait cycle (default); "
                        "whole: the clips as given (same number of actions each)")
    e.add_argument("--plot", metavar="PREFIX", help="write PREFIX_omega.png (Fig. 6.2) and PREFIX_parts.png")
    t = add_action(actions, "translate", "add extracted features to another neutral clip", run_translate)
    t.add_argument("features", help="FEATURES.json from 'style extract'")
    t.add_argument("neutral", help="the neutral clip to restyle")
    t.add_argument("-o", "--output", required=True, help="the .bvh to write")
    t.add_argument("--cycle", default="auto", choices=("auto", "whole"))
    t.add_argument("--align", default="utw", choices=("utw", "cotw"),
                   help="utw: stretch by the time ratio (the thesis); cotw: warp onto the features' reference")
    t.add_argument("--parts", default="time,movement,posture",
                   help="comma-separated parts to add; default all three")
    t.add_argument("--skate-cleanup", action="store_true", help="pin the stance foot afterwards")
    s = add_action(actions, "synthesise", "add a theme's top-k RBF features, scaled by w", run_synthesise)
    s.add_argument("neutral", help="the neutral clip (best an average cycle)")
    s.add_argument("-o", "--output", required=True, help="the .bvh to write")
    s.add_argument("--theme", help="a default theme (happy, sad, energetic, tired, feminine, masculine)")
    s.add_argument("--features", help="or a feature-set file (JSON/YAML)")
    s.add_argument("-k", type=int, default=None, help="number of top features; default all")
    s.add_argument("-w", type=float, default=1.0, help="weight; negative inverts the theme")


def _clip(path, cycle):
    from motion_core import load_motion
    from motion_core.cycles import walk_cycles
    from motion_core.errors import SegmentationError

    clip = load_motion(path)
    if cycle == "whole":
        return clip
    cycles = walk_cycles(clip, order="middle")  # a middle cycle: steady walking
    if not cycles:
        raise SegmentationError(f"{path}: no accepted gait cycle; pass --cycle whole to use the clip as it is")
    return cycles[0]


def run_extract(args):
    """``affectlab style extract``: the movement, posture and time parts of a stylistic
    clip, written as JSON; returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``stylistic`` (the clip), ``neutral`` (candidate neutral
        clips), ``output`` (FEATURES.json), ``cycle`` (``auto`` or ``whole``) and ``plot``
        (a file prefix, optional).
    """
    import time

    from motion_core.style.extraction import extract_style

    stylistic = _clip(args.stylistic, args.cycle)
    neutrals = [_clip(n, args.cycle) for n in args.neutral]
    t0 = time.perf_counter()
    features = extract_style(stylistic, neutrals)
    curves = features.curves
    features.save(args.output)
    import numpy as np

    print(f"wrote {args.output} in {time.perf_counter() - t0:.2f} s: neutral {features.metadata['neutral']} "
          f"(Eq. 6.14 score {max(features.metadata['neutral_scores'].values()):.3f}), time ratio "
          f"{features.time_ratio:.3f}, omega median {np.nanmedian(features.omega):.2f} Hz")
    if args.plot:
        from motion_core.style.plots import plot_omega, plot_parts
        from motion_core.preparation import unwrap_angles

        plot_omega(curves, f"{args.plot}_omega.png")
        plot_parts(features, unwrap_angles(stylistic).values, f"{args.plot}_parts.png")
        print(f"wrote {args.plot}_omega.png and {args.plot}_parts.png")
    return 0


def run_translate(args):
    """``affectlab style translate``: extracted features added to another neutral clip;
    returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``features`` (FEATURES.json), ``neutral``, ``output`` (the
        .bvh), ``cycle``, ``align`` (``utw`` or ``cotw``), ``parts`` (comma-separated) and
        ``skate_cleanup``.
    """
    from motion_core.bvh import write_bvh
    from motion_core.errors import ParameterError
    from motion_core.style.extraction import load_style_features, translate_style

    parts = {p.strip() for p in args.parts.split(",") if p.strip()}
    unknown = parts - {"time", "movement", "posture"}
    if unknown or not parts:
        raise ParameterError(f"--parts: allowed time, movement, posture; got {args.parts!r}")
    if not args.output.lower().endswith(".bvh"):
        raise ParameterError(f"output must be a .bvh file; got {args.output!r}")
    features = load_style_features(args.features)
    out = translate_style(features, _clip(args.neutral, args.cycle), time="time" in parts,
                          movement="movement" in parts, posture="posture" in parts, align=args.align,
                          skate_cleanup=args.skate_cleanup)
    write_bvh(out, args.output)
    print(f"wrote {args.output}: {out.n_frames} frames ({', '.join(sorted(parts))})")
    return 0


def run_synthesise(args):
    """``affectlab style synthesise``: a theme's top-``k`` RBF features added to a neutral
    clip, scaled by ``w``; returns 0.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``neutral``, ``output`` (the .bvh), ``theme`` or
        ``features`` (a feature-set file), ``k`` (top features; all by default) and ``w``
        (the weight; negative inverts).
    """
    from motion_core.bvh import write_bvh
    from motion_core.errors import ParameterError
    from motion_core.style import load_feature_set, synthesise
    from motion_core.style.themes import default_feature_set
    from motion_core.io import load_motion

    if (args.theme is None) == (args.features is None):
        raise ParameterError("give either --theme or --features")
    neutral = load_motion(args.neutral)
    fset = default_feature_set(args.theme, neutral) if args.theme else load_feature_set(args.features)
    out = synthesise(neutral, fset, k=args.k, w=args.w)
    write_bvh(out, args.output)
    print(f"wrote {args.output}: theme {fset.theme}, k {out.metadata['synthesised']['k']}, w {args.w:g}")
    return 0


STUDY_TYPE = StyleStudyType()
