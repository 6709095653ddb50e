"""The verification report, from run and study files only (reports/README.md).

One package: the readers and the document (data, document, context, plots, sections, checks,
maps), one module per case (cases/), the weir's shared file readers (weir_data), the SPH
against finite-volume comparison (fv/compare), and the command lines (make_report,
weir_figures; started by reports/make_report.py and reports/weir_figures.py, or as
`python3 -m nappe_report.<module>` with reports/ on the module path)."""
