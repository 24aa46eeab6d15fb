"""railfmu studies: many runs of an FMI 2.0 co-simulation FMU on Dask.

``python -m railfmu study STUDY.toml`` expands the study file into runs
(:mod:`railfmu.studyfile`), runs them on a Dask cluster or serially
(:mod:`railfmu.runner`, each worker reusing one FMU instance from
:mod:`railfmu.simulator`), computes the metrics of every run
(:mod:`railfmu.metrics`), stores each finished run at once (:mod:`railfmu.store`)
and writes the analyses next to the table: the bifurcation diagram and critical
speeds (:mod:`railfmu.critical_speed`) and the Monte Carlo statistics
(:mod:`railfmu.montecarlo`).
"""

from .studyfile import Study, load_study

__all__ = ["Study", "load_study"]
