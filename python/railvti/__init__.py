"""Studies with the railvti FMUs: parameter sweeps on Dask, plots and the validation report.

The FMUs are the physics (MODEL.md); this package only drives them, through fmpy, the way any
FMI 2.0 co-simulation master would.
"""

__version__ = "0.1.0"
