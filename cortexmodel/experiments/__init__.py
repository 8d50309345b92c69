"""Experiments: configs of the Waterloo paradigm, runs, and reports against chapter IV."""

from cortexmodel.experiments.config import ExperimentConfig, Factors, load_experiment
from cortexmodel.experiments.runner import TrialTask, plan_trials, run_experiment, simulate_trials

__all__ = [
    "ExperimentConfig",
    "Factors",
    "TrialTask",
    "load_experiment",
    "plan_trials",
    "run_experiment",
    "simulate_trials",
]
