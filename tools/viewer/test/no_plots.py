"""Stands in for scripts/plot_compare.py in the browser test (DROGUE_PLOT_SCRIPT): the test
looks at view.html only, and the PNG plots would cost it seconds."""
