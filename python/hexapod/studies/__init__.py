"""The paper's studies (not the library API): the kinematic evaluation's sensitivity study
(``evaluation_study``), the static forward-kinematics comparison (``fk_study``), the dynamic
tracking simulation of movements A and B (``tracking``), the whole reproduction (``reproduce``) and
the report they are written into (``report``).

Each study is run by a ``hexapod`` command (``hexapod evaluate --sensitivity``, ``hexapod fk-study``,
``hexapod track``, ``hexapod reproduce``); the API they are built on is ``hexapod``,
``hexapod.evaluation`` and ``hexapod.geometry_io``.
"""
