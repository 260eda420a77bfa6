"""Type checks of the Python API's arguments: a wrong type is a TypeError naming the argument
(pybind11 would say "incompatible function arguments" or "Unable to cast Python instance to
C++ type"); the values themselves are checked by the engine, with the command line's words."""

import numbers
import os


def _got(value):
    return f"{value!r} ({type(value).__name__})"


def text(name, value):
    """`value`, a str."""
    if not isinstance(value, str):
        raise TypeError(f"{name}: expected a str, got {_got(value)}")
    return value


def number(name, value):
    """`value` as a float: a real number, not a bool (nor a str to parse)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name}: expected a number, got {_got(value)}")
    return float(value)


def optional_number(name, value):
    """None, or number(name, value)."""
    return None if value is None else number(name, value)


def integer(name, value):
    """`value`, an int (not a bool)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name}: expected an int, got {_got(value)}")
    return int(value)


def flag(name, value):
    """`value`, a bool."""
    if not isinstance(value, bool):
        raise TypeError(f"{name}: expected True or False, got {_got(value)}")
    return value


def path(name, value):
    """`value` (a str or os.PathLike) as a str."""
    if not isinstance(value, (str, os.PathLike)):
        raise TypeError(f"{name}: expected a path (str or os.PathLike), got {_got(value)}")
    return os.fspath(value)
