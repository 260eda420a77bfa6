"""The matplotlib backend of drogue's plot scripts (Agg: no display needed).

pyplot(script) returns matplotlib.pyplot, or exits with status 10 when matplotlib is missing:
drogue (tools/drogue/plotting.h, kPlotNoMatplotlibStatus) then tries its next interpreter,
and sets DROGUE_PLOT_CANDIDATE while it has one, so only the last attempt says why."""

import os
import sys

NO_MATPLOTLIB_STATUS = 10  # tools/drogue/plotting.h: kPlotNoMatplotlibStatus


def pyplot(script):
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        if not os.environ.get("DROGUE_PLOT_CANDIDATE"):
            sys.stderr.write(f"{script}: matplotlib is not installed (python3-matplotlib)\n")
        sys.exit(NO_MATPLOTLIB_STATUS)
    return plt
