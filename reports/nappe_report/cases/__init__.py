"""One small module per case: nappe_report/cases/<case name>.py defines TITLE (and optionally
INTRO) and build(ctx), which adds the case's own figures through ctx (see
nappe_report/context.py). Cases without a module get generic.py."""
import importlib

KNOWN = ["elliptical_drop", "hydrostatic_tank", "dam_break_front", "dam_break_pressure", "weir", "weir_steady"]


def module_for(case_name):
    """The case's module; generic.py for a case without one (a module here that is not a case's,
    such as snapshots.py, has no build())."""
    try:
        mod = importlib.import_module(f"{__name__}.{case_name}")
    except (ModuleNotFoundError, ValueError):  # ValueError: a name that is no module name
        mod = None
    return mod if hasattr(mod, "build") else importlib.import_module(f"{__name__}.generic")


def has_own_module(case_name):
    return case_name != "generic" and module_for(case_name).__name__ == f"{__name__}.{case_name}"
