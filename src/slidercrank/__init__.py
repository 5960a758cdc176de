"""slidercrank: vibrations of slider-crank mechanisms (Neubauer 1963; Ansari & Khan 1986).

Modules, one per physical idea: ``cases`` (parameter sets), ``published`` (the seeds' numbers),
``kinematics`` (rigid-body motion), ``reactions`` (pin forces), ``modal``, ``beam``,
``stability``, ``ritz``, ``periodic``, ``multibody`` and ``scorecard``.
"""
__version__ = "0.1.0"
