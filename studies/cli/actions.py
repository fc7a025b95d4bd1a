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


def add_action(actions, name: str, help_text: str, run):
    """Add the action ``affectlab COMMAND NAME``, which calls ``run(args)``.

    Parameters
    ----------
    actions : argparse._SubParsersAction
        The command's actions (:func:`add_actions`).
    name : str
        The action's name.
    help_text : str
        Its line in ``affectlab COMMAND --help``.
    run : callable
        What the action does: called with the parsed arguments, it returns the exit status.

    Returns
    -------
    argparse.ArgumentParser
        The action's parser, to which its arguments are added.
    """
    action = actions.add_parser(name, help=help_text)
    action.set_defaults(run=run)
    return action
