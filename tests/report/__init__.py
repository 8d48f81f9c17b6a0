"""secrun.report: traces, plots, graphs, recordings and the viewer."""
