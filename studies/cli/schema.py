"""``affectlab schema NAME``: the JSON Schema of a configuration format."""


def add_parser(sub):
    """Add the ``affectlab schema`` parser to ``sub``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of ``affectlab``: the command's parser is added to it, with its
        ``run`` function as the ``run`` default.
    """
    from studies.schemas import schemas

    # the registered study types' formats too: the parser is made after registration
    p = sub.add_parser("schema", help="print the JSON Schema of a configuration format")
    p.add_argument("name", nargs="?", choices=sorted(schemas()), help="the format")
    p.add_argument("--markdown", action="store_true", help="print the Markdown reference of every format")
    p.set_defaults(run=run)


def run(args):
    """Run ``affectlab schema``; returns the exit status (0).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line: ``name`` (a configuration format, optional) and
        ``markdown`` (print the reference of every format).
    """
    from motion_core.errors import ParameterError
    from studies.schemas import json_schema, reference_markdown, schemas

    if args.markdown:
        print(reference_markdown(), end="")
    elif args.name:
        print(json_schema(args.name))
    else:
        raise ParameterError(f"give a format ({', '.join(schemas())}) or --markdown")
    return 0
