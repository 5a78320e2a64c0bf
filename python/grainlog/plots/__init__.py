"""The figures and tables that ``grainlog-reanalyze`` and the scripts draw
from its CSV tables and from logs (matplotlib), each a module run as
``python3 -m grainlog.plots.NAME ...``: plot_macro (Figure 2), macro_table
(the macroscopic numbers beside the paper's), multiscale_figures (Figures
3-5), field_map, collapse_figure, chi4_figure (Figure 6), compare_figure;
macro_series holds what they share."""
