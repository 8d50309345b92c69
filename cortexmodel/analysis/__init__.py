"""Kinematic analysis of grasping recordings (chapter IV, sections 2-4).

Read trials (:func:`read_trial`, CSV or C3D), analyse them (:func:`analyze_recordings`) and
summarise per condition (:func:`summarize`); :func:`write_outputs` writes the tables, figures
and ``summary.json``. See ``docs/analysis.md``.
"""

from cortexmodel.analysis.conditions import (
    Condition,
    condition_for,
    condition_from_filename,
    load_manifest,
    parse_condition,
)
from cortexmodel.analysis.measures import MEASURES, compute_measures, vector_angle
from cortexmodel.analysis.pipeline import (
    SNAPSHOT_MEASURES,
    AnalysisResult,
    AnalysisWarning,
    Exclusion,
    TrialAnalysis,
    analyze_recording,
    analyze_recordings,
    load_recordings,
    summarize,
)
from cortexmodel.analysis.processing import AnalysisSettings, Gap, TrialExcluded
from cortexmodel.analysis.recording import (
    CSV_COLUMNS,
    MARKERS,
    Recording,
    read_trial,
    write_trial_c3d,
    write_trial_csv,
)

__all__ = [
    "CSV_COLUMNS",
    "MARKERS",
    "MEASURES",
    "SNAPSHOT_MEASURES",
    "AnalysisResult",
    "AnalysisSettings",
    "AnalysisWarning",
    "Condition",
    "Exclusion",
    "Gap",
    "Recording",
    "TrialAnalysis",
    "TrialExcluded",
    "analyze_recording",
    "analyze_recordings",
    "compute_measures",
    "condition_for",
    "condition_from_filename",
    "load_manifest",
    "load_recordings",
    "parse_condition",
    "read_trial",
    "summarize",
    "vector_angle",
    "write_trial_c3d",
    "write_trial_csv",
]
