#!/usr/bin/python3
"""The layout's rules, read from the tree (docs/architecture.md, "Dependencies").

Usage: check_layers.py [REPO]   exit 0 when every rule holds, 1 with one line per breach.

1. Every `#include "core/…"` or `"legacy_euler/…"` in a library folder names its own folder
   or one its target links (PUBLIC or INTERFACE, transitively: the CMakeLists.txt of each
   folder): no include runs upward or sideways past the graph.
2. Every file of core/<folder> declares its names in drogue::core::<folder> (sub-namespaces
   nest inside it), legacy_euler/ in drogue::legacy_euler; a linked folder's namespace is
   reopened for forward declarations only.
3. python/ includes nothing from tools/.
"""
import os
import re
import sys

REPO = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                       os.path.join(os.path.dirname(__file__), ".."))
# Each library folder and its CMake target's name (drogue::<name>).
FOLDERS = {"core/models": "models", "core/output": "output", "core/numerics": "numerics",
           "core/multibody": "multibody", "core/quaternion": "quaternion",
           "core/sequence": "sequence", "core/io": "io", "legacy_euler": "legacy_euler",
           "core/compare": "compare", "core/sweep": "sweep", "core/app": "app"}
TARGET_FOLDER = {t: f for f, t in FOLDERS.items()}
SOURCES = (".h", ".cc")
LINK = re.compile(r"target_link_libraries\(\s*drogue_(\w+)\s+(PUBLIC|INTERFACE)([^)]*)\)", re.S)
INCLUDE = re.compile(r'^\s*#\s*include\s+"((?:core/\w+|legacy_euler)/[^"]+)"', re.M)
NAMESPACE = re.compile(r"^namespace\s+(drogue::[\w:]+)\s*\{(.*?)^\}  // namespace \1$",
                       re.M | re.S)
FORWARD = re.compile(r"^\s*(?:(?:struct|class)\s+\w+;.*|//.*|)$")


def direct_links():
    links = {}
    for folder, target in FOLDERS.items():
        text = open(os.path.join(REPO, folder, "CMakeLists.txt")).read()
        deps = set()
        for m in LINK.finditer(text):
            if m.group(1) == target:
                deps |= set(re.findall(r"drogue::(\w+)", m.group(3)))
        links[target] = {d for d in deps if d in TARGET_FOLDER}
    return links


def closure(links, target):
    seen, todo = set(), [target]
    while todo:
        for d in links[todo.pop()]:
            if d not in seen:
                seen.add(d)
                todo.append(d)
    return seen


def sources(folder):
    root = os.path.join(REPO, folder)
    for name in sorted(os.listdir(root)):
        if name.endswith(SOURCES):
            yield os.path.join(folder, name), open(os.path.join(root, name)).read()


def main():
    breaches = []
    links = direct_links()
    for folder, target in FOLDERS.items():
        allowed = {folder} | {TARGET_FOLDER[d] for d in closure(links, target)}
        expected_ns = "drogue::" + (folder.replace("/", "::"))
        for path, text in sources(folder):
            for inc in INCLUDE.findall(text):
                inc_folder = "legacy_euler" if inc.startswith("legacy_euler/") else \
                    "/".join(inc.split("/")[:2])
                if inc_folder not in allowed:
                    breaches.append(f"{path}: includes {inc}, but drogue_{target} does not "
                                    f"link drogue::{FOLDERS.get(inc_folder, inc_folder)}")
            for ns, body in NAMESPACE.findall(text):
                if ns == expected_ns or ns.startswith(expected_ns + "::"):
                    continue
                # A linked folder's namespace may be reopened for forward declarations only.
                owner = next((f for f in allowed if ns == "drogue::" + f.replace("/", "::")),
                             None)
                if owner is None or not all(FORWARD.match(l) for l in body.splitlines()):
                    breaches.append(f"{path}: names declared in namespace {ns}, expected "
                                    f"{expected_ns}")
    for d, _, files in os.walk(os.path.join(REPO, "python")):
        for name in files:
            if name.endswith(SOURCES):
                text = open(os.path.join(d, name)).read()
                for inc in re.findall(r'^\s*#\s*include\s+"(tools/[^"]+)"', text, re.M):
                    breaches.append(f"{os.path.relpath(os.path.join(d, name), REPO)}: "
                                    f"includes {inc} (python/ includes nothing from tools/)")
    for b in breaches:
        print(b)
    return 1 if breaches else 0


if __name__ == "__main__":
    sys.exit(main())
