"""FV (OpenFOAM interFoam) side of the report: compare.py draws SPH against FV."""
