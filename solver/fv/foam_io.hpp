#pragma once
// Reading what OpenFOAM wrote (ASCII, uncompressed): the internal field of a volScalarField
// or volVectorField, and the time series of function objects in postProcessing/ (probes,
// volFieldValue), stitched across the restarts of a segmented run.
#include <filesystem>
#include <string>
#include <vector>

namespace nappe::fv {

// internalField of a field file: n values (scalars) or 3n (vectors, x y z per cell).
// "uniform v" is expanded to `n_cells` values. Throws std::runtime_error on malformed input.
std::vector<double> read_internal_field(const std::filesystem::path& file, std::size_t n_cells = 0);

struct Series {
  std::vector<double> t;
  std::vector<std::vector<double>> rows;  // per time: every value on the line after the time
};

// One function-object file, e.g. postProcessing/columns/<start>/alpha.water: '#' lines are
// headers, each other line is a time and its values; "(a b c)" vectors give three values.
Series read_series_file(const std::filesystem::path& file);

// All start-time folders of postProcessing/<object>/, each file `file` in them, in time
// order; where a later start overlaps an earlier one, the later one wins.
Series read_series(const std::filesystem::path& case_dir, const std::string& object, const std::string& file);

// Time folder names of a case (numbers, sorted), e.g. 0, 0.14, 0.28.
std::vector<std::pair<double, std::filesystem::path>> time_dirs(const std::filesystem::path& case_dir);

// The folder whose time is t (within 1e-6 relative); empty path when there is none.
std::filesystem::path time_dir(const std::filesystem::path& case_dir, double t);

}  // namespace nappe::fv
