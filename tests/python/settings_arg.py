"""The NAME=VALUE argument of the scripts that pass VocalFold parameters on
(`--set`, `--base`): one parser, so that they all refuse malformed text alike."""
import argparse


def name_value(text):
    """'name=value' -> (name, value), both text; an argparse `type`, so a text without
    '=' or without a name is refused with argparse's usage message."""
    name, sep, value = text.partition('=')
    if not sep or not name:
        raise argparse.ArgumentTypeError(f'{text!r}: expected NAME=VALUE')
    return name, value
