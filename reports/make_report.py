#!/usr/bin/env python3
"""Renders verification-report.pdf and its manifest: the command line of nappe_report.make_report
(its docstring lists the options; `make_report.py --help`). The package nappe_report sits beside
this file, so that Python finds it from here without a path of its own. `nappe report` runs it
too: a Python without the report's packages gets one `nappe: error:` line and exit code 2."""
import sys

try:
    from nappe_report.make_report import main
except ImportError as e:
    missing = getattr(e, "name", None) or str(e)
    print(f"nappe: error: report: {sys.executable} cannot import {missing} ({e}); the report needs numpy, "
          "matplotlib and reportlab: on Debian `apt-get install python3-numpy python3-matplotlib python3-reportlab`, "
          "or name a Python that has them with NAPPE_PYTHON=/path/to/python3", file=sys.stderr)
    sys.exit(2)

if __name__ == "__main__":
    sys.exit(main())
