#include "io/vtk_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <stdexcept>

#include <fmt/format.h>

#include "io/checked_file.hpp"

namespace nappe {

void write_vtp(const std::string& path, const Particles& ps, double t) {
  const std::string tmp = path + ".tmp";
  try {
    CheckedFile out(tmp, CheckedFile::Mode::fresh);
    const std::size_t n = ps.size();
    out.print("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    out.print(
        "<PolyData>\n<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
        "format=\"ascii\">{:.17g}</DataArray></FieldData>\n",
        t);
    out.print(
        "<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
        "NumberOfPolys=\"0\">\n",
        n, n);
    out.print("<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for (std::size_t i = 0; i < n; ++i) out.print("{:.10g} {:.10g} 0\n", ps.x[i], ps.y[i]);
    out.print("</DataArray></Points>\n<PointData Scalars=\"pressure\" Vectors=\"velocity\">\n");
    out.print("<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for (std::size_t i = 0; i < n; ++i) out.print("{:.10g} {:.10g} 0\n", ps.u[i], ps.v[i]);
    out.print("</DataArray>\n<DataArray type=\"Float64\" Name=\"density\" format=\"ascii\">\n");
    for (std::size_t i = 0; i < n; ++i) out.print("{:.12g}\n", ps.rho[i]);
    out.print("</DataArray>\n<DataArray type=\"Float64\" Name=\"pressure\" format=\"ascii\">\n");
    for (std::size_t i = 0; i < n; ++i) out.print("{:.10g}\n", ps.p[i]);
    out.print("</DataArray>\n<DataArray type=\"Float64\" Name=\"mass\" format=\"ascii\">\n");
    for (std::size_t i = 0; i < n; ++i) out.print("{:.12g}\n", ps.m[i]);
    out.print("</DataArray>\n<DataArray type=\"Int32\" Name=\"kind\" format=\"ascii\">\n");
    for (std::size_t i = 0; i < n; ++i) out.print("{}\n", static_cast<int>(ps.kind[i]));
    out.print("</DataArray>\n<DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n");
    for (std::size_t i = 0; i < n; ++i) out.print("{}\n", ps.id[i]);
    if (std::any_of(ps.zone.begin(), ps.zone.end(), [](std::uint8_t z) { return z != 0; })) {
      // open boundaries: 0 in the domain, k + 1 in the buffer of boundary k (boundaries/)
      out.print("</DataArray>\n<DataArray type=\"Int32\" Name=\"zone\" format=\"ascii\">\n");
      for (std::size_t i = 0; i < n; ++i) out.print("{}\n", static_cast<int>(ps.zone[i]));
    }
    out.print(
        "</DataArray>\n</PointData>\n<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    for (std::size_t i = 0; i < n; ++i) out.print("{}\n", i);
    out.print("</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    for (std::size_t i = 0; i < n; ++i) out.print("{}\n", i + 1);
    out.print("</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n");
    out.close();
  } catch (const WriteError& e) {
    std::remove(tmp.c_str());  // not a half snapshot beside the last whole one
    throw_write_error(path, e.err);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw_write_error(path, errno);
}

std::string VtkSeries::write(const Particles& ps, double t) {
  const std::string name = fmt::format("snapshot_{:04d}.vtp", entries_.size());
  write_vtp(dir_ + "/" + name, ps, t);
  entries_.emplace_back(t, name);
  std::string pvd = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [time, file] : entries_)
    pvd += fmt::format("<DataSet timestep=\"{:.10g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", time, file);
  pvd += "</Collection>\n</VTKFile>\n";
  write_file(dir_ + "/snapshots.pvd", pvd);
  return name;
}

}  // namespace nappe
