#include "run/checkpoint.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>

#include "geometry/scene.hpp"
#include "input/case_file.hpp"
#include "io/checked_file.hpp"
#include "io/fnv1a.hpp"
#include "io/input_file.hpp"
#include "io/memory_limit.hpp"

namespace nappe {

namespace {

constexpr char kMagic[8] = {'N', 'A', 'P', 'P', 'E', 'R', 'S', 'T'};
constexpr std::uint32_t kFormatVersion = 6;  // 2: the FNV-1a hash of probes.csv; 3: open boundaries (zone,
                                             // ledger, states); 4: the neighbour lists' positions; 5: the
                                             // steady monitor's readings and stored mass; 6: gate_shift

// Every field of Particles is saved below, in for_each_field's order (particles/particles.hpp):
// a new field, or another order, is another format.
static_assert(kParticleFieldCount == 14, "Particles gained or lost a field: bump kFormatVersion");
// The counters are saved as one block of seventeen 8-byte fields, no padding (format version 4).
static_assert(std::is_trivially_copyable_v<RunCounters> && sizeof(RunCounters) == 17 * 8,
              "RunCounters changed: bump kFormatVersion");

// Appends raw values to a byte buffer.
struct Out {
  std::string buf;
  template <class T> void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    buf.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T> void vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    pod<std::uint64_t>(v.size());
    buf.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    buf.append(s);
  }
};

// Reads them back, every length checked against what is left of the file.
struct In {
  const std::string& buf;
  std::size_t pos;
  std::size_t end;
  const std::string& path;
  [[noreturn]] void fail(const std::string& what) const { throw CaseError(fmt::format("{}: {}", path, what)); }
  void need(std::size_t n) const {
    if (n > end - pos) fail("truncated restart file");
  }
  template <class T> T pod() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, buf.data() + pos, sizeof v);
    pos += sizeof v;
    return v;
  }
  template <class T> std::vector<T> vec() {
    const auto n = pod<std::uint64_t>();
    if (n > (end - pos) / sizeof(T)) fail("truncated restart file");
    std::vector<T> v(n);
    if (n > 0) std::memcpy(v.data(), buf.data() + pos, n * sizeof(T));  // an empty vector's data() may be null
    pos += n * sizeof(T);
    return v;
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    need(n);
    std::string s = buf.substr(pos, n);
    pos += n;
    return s;
  }
};

void put_particles(Out& o, const Particles& ps) {
  for_each_field(ps, [&](const char*, const auto& f) { o.vec(f); });
}

Particles get_particles(In& in) {
  Particles ps;
  for_each_field(ps, [&](const char*, auto& f) { f = in.vec<typename std::decay_t<decltype(f)>::value_type>(); });
  const std::size_t n = ps.size();
  for_each_field(ps, [&](const char*, const auto& f) {
    if (f.size() != n) in.fail("corrupt restart file: particle fields of different lengths");
  });
  for (Kind k : ps.kind)
    if (static_cast<unsigned>(k) > static_cast<unsigned>(Kind::wall_dummy))
      in.fail("corrupt restart file: bad particle kind");
  return ps;
}

}  // namespace

// Of the contents only: the resolved configuration without the case file's path (which its
// first line names), so that the same case given by another path, or moved, resumes.
std::uint64_t case_fingerprint(const Case& c) {
  Case contents = c;
  contents.source_path.clear();
  contents.source_dir.clear();
  const std::string text = resolved_toml(contents);
  return fnv1a(text.data(), text.size());
}

std::string restart_path(const std::string& dir) { return (std::filesystem::path(dir) / "restart.bin").string(); }

void write_checkpoint(const std::string& path, const Checkpoint& ck) {
  Out o;
  o.buf.append(kMagic, sizeof kMagic);
  o.pod(kFormatVersion);
  o.pod(ck.case_fingerprint);
  o.pod(ck.counters);
  o.pod(ck.csv_bytes);
  o.pod(ck.csv_hash);
  o.pod<std::uint64_t>(ck.snapshots.size());
  for (const auto& [t, name] : ck.snapshots) {
    o.pod(t);
    o.str(name);
  }
  o.pod<std::uint64_t>(ck.probe_states.size());
  for (const auto& s : ck.probe_states) o.vec(s);
  o.pod<std::uint64_t>(ck.boundary_states.size());
  for (const auto& s : ck.boundary_states) o.vec(s);
  put_particles(o, ck.particles);
  o.vec(ck.list_x);
  o.vec(ck.list_y);
  o.pod(fnv1a(o.buf.data(), o.buf.size()));

  write_file(path, o.buf, true);  // on the disk before it replaces the old one
}

Checkpoint read_checkpoint(const std::string& path, std::uint64_t max_bytes) {
  if (not_a_regular_file(path) == "it does not exist")
    throw CaseError(
        fmt::format("{}: cannot open the restart file (was the run started with --checkpoint-every, "
                    "or interrupted?)",
                    path));
  const double memory = 0.5 * memory_limit().bytes;
  return parse_checkpoint(read_input_file(path, "restart file", std::min<std::uint64_t>(max_bytes, memory)), path);
}

std::uint64_t restart_size_bound(const Case& c, std::size_t n_events, std::size_t n_probes) {
  const double particles = 2 * estimate_particle_count(c) + 1000;  // the estimate is rough (walls, buffers)
  const double bytes = double(256 << 20) + 128 * particles + 8.0 * 64 * double(n_events + 1) * double(n_probes + 1);
  return bytes < 1.8e19 ? std::uint64_t(bytes) : UINT64_MAX;
}

Checkpoint parse_checkpoint(const std::string& buf, const std::string& path) {
  In in{buf, 0, buf.size(), path};
  if (buf.size() < sizeof kMagic + sizeof kFormatVersion + sizeof(std::uint64_t) ||
      std::memcmp(buf.data(), kMagic, sizeof kMagic) != 0)
    in.fail("not a nappe restart file");
  in.end = buf.size() - sizeof(std::uint64_t);
  std::uint64_t stored;
  std::memcpy(&stored, buf.data() + in.end, sizeof stored);
  if (stored != fnv1a(buf.data(), in.end))
    in.fail("corrupt restart file (checksum mismatch): it was cut short or altered");
  in.pos = sizeof kMagic;
  const auto version = in.pod<std::uint32_t>();
  if (version != kFormatVersion)
    in.fail(fmt::format("restart file of format version {}, this nappe reads version {}", version, kFormatVersion));
  Checkpoint ck;
  ck.case_fingerprint = in.pod<std::uint64_t>();
  ck.counters = in.pod<RunCounters>();
  ck.csv_bytes = in.pod<std::uint64_t>();
  ck.csv_hash = in.pod<std::uint64_t>();
  const auto n_snap = in.pod<std::uint64_t>();
  for (std::uint64_t k = 0; k < n_snap; ++k) {
    const double t = in.pod<double>();
    ck.snapshots.emplace_back(t, in.str());
  }
  const auto n_probes = in.pod<std::uint64_t>();
  for (std::uint64_t k = 0; k < n_probes; ++k) ck.probe_states.push_back(in.vec<double>());
  const auto n_boundaries = in.pod<std::uint64_t>();
  for (std::uint64_t k = 0; k < n_boundaries; ++k) ck.boundary_states.push_back(in.vec<double>());
  ck.particles = get_particles(in);
  ck.list_x = in.vec<double>();
  ck.list_y = in.vec<double>();
  if (!(ck.list_x.empty() && ck.list_y.empty()) &&
      (ck.list_x.size() != ck.particles.size() || ck.list_y.size() != ck.particles.size()))
    in.fail("corrupt restart file: neighbour-list positions of another length");
  if (in.pos != in.end) in.fail("corrupt restart file: trailing bytes");
  return ck;
}

Checkpoint load_for_resume(const Case& c, const std::string& dir, std::size_t n_events, std::size_t n_probes,
                           std::size_t n_boundaries) {
  const std::string path = restart_path(dir);
  try {
    Checkpoint ck = read_checkpoint(path, restart_size_bound(c, n_events, n_probes));
    const auto fail = [&](const std::string& what) { throw CaseError(fmt::format("{}: {}", path, what)); };
    if (ck.case_fingerprint != case_fingerprint(c))
      fail(
          "was written for another configuration (case file, --dx, --t-end or --set differ); resume with the "
          "same case and options, or start afresh without --resume");
    if (ck.counters.next_event > n_events || ck.probe_states.size() != n_probes ||
        ck.boundary_states.size() != n_boundaries)
      fail("does not match this case's output events, probes or open boundaries");
    return ck;
  } catch (const CaseError& e) { throw CaseError(fmt::format("{}: --resume: {}", c.source_path, e.what())); }
}

void cut_file(const Case& c, const std::string& path, std::uint64_t bytes) {
  // Through a descriptor opened without following a symlink: a link planted as probes.csv
  // would make the cut (and the appends after it) land in the file it points to.
  const int fd = ::open(path.c_str(), O_WRONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0)
    throw CaseError(fmt::format("{}: --resume: {} is missing, unreadable or a symbolic link ({})", c.source_path, path,
                                std::strerror(errno)));
  struct stat st {};
  const bool stated = ::fstat(fd, &st) == 0;
  const int err = !stated ? errno : !S_ISREG(st.st_mode) ? EINVAL : 0;
  if (err == 0 && std::uint64_t(st.st_size) >= bytes && ::ftruncate(fd, off_t(bytes)) == 0) {
    ::close(fd);
    return;
  }
  const int cut_err = errno;
  ::close(fd);
  if (err != 0)
    throw CaseError(
        fmt::format("{}: --resume: {} is not a regular file ({})", c.source_path, path, std::strerror(err)));
  if (std::uint64_t(st.st_size) < bytes)
    throw CaseError(fmt::format("{}: --resume: {} holds {} bytes, fewer than the {} the restart file expects",
                                c.source_path, path, std::uint64_t(st.st_size), bytes));
  throw CaseError(fmt::format("{}: --resume: cannot cut {} back to {} bytes: {}", c.source_path, path, bytes,
                              std::strerror(cut_err)));
}

}  // namespace nappe
