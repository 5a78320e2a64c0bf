# reanalysis: reads run outputs through log_format, never calls the engine.
# Today it holds the plotting scripts (plots/); the C++ reanalysis program
# (tessellations, coarse-graining, fits) comes with the multi-scale issue.
