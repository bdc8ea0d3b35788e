"""Simulation of compiled aircraft models (open loop now; closed loop later)."""

from upsetlab.sim.simulate import SimulationResult, initial_state, simulate

__all__ = ["SimulationResult", "initial_state", "simulate"]
