"""The `drogue` command of a pip install: runs the command-line program built with the
extension and installed inside the package (drogue/_bin/drogue), with the same arguments."""

import os
import sys


def main():
    program = os.path.join(os.path.dirname(os.path.abspath(__file__)), "_bin", "drogue")
    if not os.access(program, os.X_OK):
        sys.exit(f"drogue: {program}: the command-line program is missing from this install "
                 "(pip install . builds it; docs/python.md)")
    os.execv(program, [program] + sys.argv[1:])


if __name__ == "__main__":
    main()
