"""``affectlab consent print FORM -o OUT.html|OUT.pdf [--values VALUES.yaml]``."""
from .actions import add_action, add_actions


def add_parser(sub):
    """Add the ``affectlab consent`` parser to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    actions = add_actions(sub, "consent", "consent forms")
    r = add_action(actions, "print", "write a consent form as HTML or PDF for paper sessions", run)
    r.add_argument("form", help="a form (.md) or 'example'")
    r.add_argument("-o", "--output", required=True, help="OUT.html or OUT.pdf")
    r.add_argument("--values", help="YAML of placeholder values (e.g. a study's consent_values)")
    r.add_argument("--draft", action="store_true", help="allow unfilled placeholders")


def run(args):
    """Run ``affectlab consent print``; returns the exit status (0).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``form`` (a form's .md or ``example``), ``output``
        (``.html`` or ``.pdf``), ``values`` (a YAML of placeholder values, optional) and
        ``draft`` (allow unfilled placeholders).
    """
    from pathlib import Path

    from consent.forms import load_form, load_values
    from motion_core.errors import ParameterError

    form = load_form(args.form)
    if args.values:
        form = form.fill(**load_values(args.values))
    out = Path(args.output)
    if out.suffix.lower() == ".html":
        from motion_core.infrastructure.storage import replace_file

        replace_file(out, form.html(strict=not args.draft), mode=0o644)
    elif out.suffix.lower() == ".pdf":
        form.pdf(out, strict=not args.draft)
    else:
        raise ParameterError(f"output must end in .html or .pdf; got {args.output!r}")
    print(f"wrote {out} (form version {form.version[:12]}...)")
    return 0
