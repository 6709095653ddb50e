#!/usr/bin/env python3
"""The main job's figures of a weir run: the command line of nappe_report.weir_figures.

    /usr/bin/python3 reports/weir_figures.py runs/weir     # writes runs/weir/figures/*.png
"""
import sys

from nappe_report.weir_figures import cli

if __name__ == "__main__":
    sys.exit(cli())
