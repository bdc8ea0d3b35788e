"""Constants shared by the control tests."""

import math

STUCK = {"aileron": math.radians(5.0)}
REG3 = {"V": 100.0, "gamma": 0.0, "psi_dot": 0.0}
REG4 = {"V": 100.0, "gamma": 0.0, "psi_dot": 0.0, "beta": 0.0}
