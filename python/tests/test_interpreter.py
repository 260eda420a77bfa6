"""The interpreter is stated, not guessed: drogue knows the interpreter its extension was
built for, refuses another ABI at import with an ImportError naming both, and names them when
a run's numpy or pandas is missing (issue 26)."""
import sys
import sysconfig

import pytest

import drogue
from drogue import _build_info, _interpreter


def test_version_is_the_cmake_projects():
    import os
    import re
    from conftest import REPO
    with open(os.path.join(REPO, "CMakeLists.txt"), encoding="utf-8") as f:
        expected = re.search(r"project\(drogue VERSION ([0-9.]+)", f.read()).group(1)
    assert drogue.__version__ == expected


def test_built_for_this_interpreter():
    assert _build_info.soabi == sysconfig.get_config_var("SOABI")
    _interpreter.check_extension()


def test_another_abi_is_an_import_error_naming_both(monkeypatch):
    monkeypatch.setattr(_build_info, "soabi", "cpython-39-x86_64-linux-gnu")
    monkeypatch.setattr(_build_info, "python_executable", "/opt/python3.9/bin/python3")
    with pytest.raises(ImportError) as e:
        _interpreter.check_extension()
    message = str(e.value)
    assert "/opt/python3.9/bin/python3" in message and sys.executable in message
    assert f"-DPython3_EXECUTABLE={sys.executable}" in message


def test_a_missing_dependency_names_both_interpreters():
    with pytest.raises(ImportError) as e:
        _interpreter.require("no_such_module_for_drogue")
    message = str(e.value)
    assert sys.executable in message and _build_info.python_executable in message
