"""Chapter III: task requirements, oppositions, virtual fingers, the taxonomies and a planner.

Public API::

    from cortexmodel.opposition import load_task, plan, query, taxonomy
    result = plan(load_task("configs/tasks/screwdriver_medium.yaml"), hand.finger_widths)
    result.as_dict()   # {"oppositions": [...], "vf3": [...], "phases": [...], "reasons": [...]}
"""

from cortexmodel.opposition.planner import Plan, plan
from cortexmodel.opposition.tasks import load_task, task_files
from cortexmodel.opposition.taxonomy import query, taxonomy
from cortexmodel.opposition.vocabulary import CAPABILITIES, OPPOSITIONS, TaskRequirements

__all__ = ["CAPABILITIES", "OPPOSITIONS", "Plan", "TaskRequirements", "load_task", "plan",
           "query", "task_files", "taxonomy"]
