"""Simulation of compiled aircraft models (open loop now; closed loop later)."""

from upsetlab.sim.batch import BatchSimulationResult, simulate_batch
from upsetlab.sim.simulate import SimulationResult, initial_state, simulate, with_mean_wind

__all__ = [
    "BatchSimulationResult",
    "SimulationResult",
    "initial_state",
    "simulate",
    "simulate_batch",
    "with_mean_wind",
]
