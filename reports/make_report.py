#!/usr/bin/env python3
"""Renders verification-report.pdf and its manifest: the command line of nappe_report.make_report
(its docstring lists the options; `make_report.py --help`). The package nappe_report sits beside
this file, so that Python finds it from here without a path of its own."""
import sys

from nappe_report.make_report import main

if __name__ == "__main__":
    sys.exit(main())
