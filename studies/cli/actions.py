"""What every command with actions (``affectlab NAME ACTION ...``) declares the same way."""


def add_actions(sub, name: str, help_text: str):
    """Add the command ``affectlab NAME`` whose first word is a required ``ACTION``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The ``affectlab`` command's subparsers.
    name : str
        The command's name.
    help_text : str
        Its line in ``affectlab --help``.

    Returns
    -------
    argparse._SubParsersAction
        The command's actions, to which each action's parser is added
        (``args.action`` names the one given).
    """
    command = sub.add_parser(name, help=help_text)
    return command.add_subparsers(dest="action", metavar="ACTION", required=True)
