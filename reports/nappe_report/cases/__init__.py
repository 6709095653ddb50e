"""One small module per case: nappe_report/cases/<case name>.py defines TITLE (and optionally
INTRO) and build(ctx), which adds the case's own figures through ctx (see
nappe_report/context.py). Cases without a module get generic.py."""
import importlib

KNOWN = ["elliptical_drop", "hydrostatic_tank", "dam_break_front", "dam_break_pressure", "weir", "weir_steady"]


def module_for(case_name):
    try:
        return importlib.import_module(f"{__name__}.{case_name}")
    except ModuleNotFoundError:
        return importlib.import_module(f"{__name__}.generic")
