"""The interpreter drogue was built for, stated rather than guessed: the extension is
compiled for one Python (its ABI, e.g. cpython-311-x86_64-linux-gnu), and its runs need
numpy and pandas in that interpreter. A mismatch is an ImportError naming both interpreters
and the way out, not a crash or a bare "No module named drogue._drogue"."""

import importlib
import sys
import sysconfig

from drogue import _build_info

_REBUILD = ("build it for this one with  cmake -S . -B build -DPython3_EXECUTABLE={exe}  "
            "or  {exe} -m pip install .  (docs/python.md)")


def built_for():
    """'PATH (Python X.Y, SOABI)': the interpreter the extension was built for."""
    return (f"{_build_info.python_executable} (Python {_build_info.python_version}, "
            f"{_build_info.soabi})")


def this_interpreter():
    """'PATH (Python X.Y, SOABI)': the running interpreter."""
    v = sys.version_info
    return f"{sys.executable} (Python {v.major}.{v.minor}, {sysconfig.get_config_var('SOABI')})"


def check_extension():
    """Raises ImportError when the running interpreter cannot load the extension."""
    if sysconfig.get_config_var("SOABI") != _build_info.soabi:
        raise ImportError(
            f"drogue's extension was built for {built_for()}, not for this interpreter, "
            f"{this_interpreter()}: run it with {_build_info.python_executable}, or "
            + _REBUILD.format(exe=sys.executable))


def require(name):
    """The module `name` (numpy, pandas …), or an ImportError naming the interpreter that
    lacks it and the one drogue was built for."""
    try:
        return importlib.import_module(name)
    except ImportError as e:
        raise ImportError(
            f"drogue needs {name}, which this interpreter, {this_interpreter()}, does not "
            f"have ({e}); drogue was built for {built_for()}: run it with that one, or "
            f"install {name} here (Debian: apt-get install python3-{name})") from e
