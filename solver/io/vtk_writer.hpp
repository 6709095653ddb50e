#pragma once
// VTK XML PolyData snapshots (.vtp), one per output time, and a ParaView collection (.pvd)
// that lists them with their times. ASCII, so that any tool (and a test with VTK's own reader)
// can read them back.
#include <string>
#include <vector>

#include "particles/particles.hpp"

namespace nappe {

class VtkSeries {
 public:
  explicit VtkSeries(std::string dir) : dir_(std::move(dir)) {}
  // Writes snapshot_NNNN.vtp and rewrites snapshots.pvd; returns the file name.
  std::string write(const Particles& ps, double t);
  // Starts numbering after the given snapshots (for a resumed run).
  void restore(const std::vector<std::pair<double, std::string>>& entries) { entries_ = entries; }
  const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }

 private:
  std::string dir_;
  std::vector<std::pair<double, std::string>> entries_;
};

void write_vtp(const std::string& path, const Particles& ps, double t);

}  // namespace nappe
